// The coverage section of report.html: which scene features the checks judge, and by which judge
// (reports/coverage_matrix.hpp); an unjudged feature is flagged with its reason.
#include "reports/coverage_matrix.hpp"
#include "reports/html_parts.hpp"

namespace tramp::reports::html {

std::string coverage_section(const RunData& data) {
    if (data.coverage.empty()) return "";
    std::vector<std::vector<std::string>> rows;
    std::vector<std::string> classes;
    std::size_t unjudged = 0;
    for (const auto& row : coverage_matrix(data.coverage)) {
        rows.push_back(coverage_matrix_cells(row));
        classes.push_back(row.judged() ? "pass" : "fail");
        unjudged += !row.judged();
    }
    return "<section id=\"coverage\">\n<h2>Coverage of the scene features</h2>\n<p>" + std::to_string(unjudged) +
        " of " + std::to_string(rows.size()) +
        " features judged by no check. Each cell counts the checks that judge the model on a case with the feature "
        "against that judge: code independent of the model (exact, bullet, mujoco, modal) or a stated figure. Checks "
        "against converged, baseline or bullet_native, and SKIPPED or UNPREDICTABLE ones, judge nothing "
        "(coverage.csv).</p>\n" +
        table(coverage_matrix_header(), rows, classes, kFirstCountColumn) + "</section>\n";
}

}  // namespace tramp::reports::html
