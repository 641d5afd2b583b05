// The "What broke" section opening report.html (reports/what_broke.hpp): per suspect its
// paragraph, its three most telling checks and its ball height against the consensus.
#include "reports/charts.hpp"
#include "reports/html_parts.hpp"
#include "reports/number_format.hpp"
#include "reports/svg.hpp"
#include "reports/what_broke.hpp"

namespace tramp::reports::html {

namespace {

std::string parting_caption(const Parting& p) {
    std::string text = p.suspect_engine + " against " + p.consensus_engine + ", the tube ± " +
        display_number(p.tube, 3) + " m (the widest apex tolerance of the case's checks, at least " +
        display_number(kTubeFloor) + " m): ";
    text += p.parted ? "they first part by more than it at t = " + display_number(*p.parted, 4) + " s"
                     : "they stay within it";
    text += p.horizon ? ", up to the predictable horizon t = " + display_number(*p.horizon, 4) + " s (truth.csv)."
                      : ", over the whole run (every phase is predictable, or the case has no truth).";
    return text;
}

}  // namespace

std::string diagnosis_section(const RunData& data) {
    if (data.diagnosis.empty()) return "";
    std::string s = "<section id=\"what-broke\">\n<h2>What broke</h2>\n";
    for (const auto& v : what_broke(data)) {
        s += "<p>" + xml_escaped(v.paragraph) + "</p>\n";
        if (!v.telling.empty()) {
            std::vector<std::vector<std::string>> rows;
            for (const auto* c : v.telling) rows.push_back(check_row(*c));
            s += table(check_header(), rows, std::vector<std::string>(rows.size(), "fail"), 5);
        }
        if (v.parting)
            s += "<figure>\n" + parting_chart(*v.parting) + "<figcaption>" + xml_escaped(parting_caption(*v.parting)) +
                "</figcaption>\n</figure>\n";
    }
    return s + "</section>\n";
}

}  // namespace tramp::reports::html
