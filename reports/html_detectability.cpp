// The detectability section of report.html: tramp detect's smallest caught change per parameter.
#include "reports/html_parts.hpp"
#include "reports/number_format.hpp"
#include "tables/xml_text.hpp"

namespace tramp::reports::html {

std::string detectability_section(const RunData& data) {
    if (data.detectability.empty()) return "";
    std::vector<std::vector<std::string>> rows;
    for (const auto& r : data.detectability)
        rows.push_back({r.parameter,
                        r.smallest_relative_change ? display_number(*r.smallest_relative_change, 2) : "none", r.check});
    return "<section id=\"detectability\">\n<h2>Detectability</h2>\n<p>The smallest relative change of each "
           "physical parameter, in the model's run alone, that fails a validation check (<code>tramp "
           "detect</code>: the other engines and the converged truth keep the scene as written; to a factor "
           "2, the smaller of the two signs).</p>\n" +
        table({"parameter", "smallest relative change", "first check that failed"}, rows) + "</section>\n";
}

}  // namespace tramp::reports::html
