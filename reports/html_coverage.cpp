// The coverage section of report.html: which scene features the checks judge, for which engine
// (reports/coverage_matrix.hpp); a feature unjudged for an engine it applies to is flagged with its reason.
#include "reports/coverage_matrix.hpp"
#include "reports/html_parts.hpp"

namespace tramp::reports::html {

std::string coverage_section(const RunData& data) {
    if (data.coverage.empty()) return "";
    std::vector<std::vector<std::string>> rows;
    std::vector<std::string> classes;
    std::size_t unjudged = 0;
    const CoverageMatrix matrix = coverage_matrix(data.coverage);
    for (const auto& row : matrix.rows) {
        rows.push_back(coverage_matrix_cells(row));
        classes.push_back(row.judged() ? "pass" : "fail");
        unjudged += !row.judged();
    }
    return "<section id=\"coverage\">\n<h2>Coverage of the scene features</h2>\n<p>" + std::to_string(unjudged) +
        " of " + std::to_string(rows.size()) +
        " features unjudged for an engine they apply to. Each cell counts the checks that judge that engine on a "
        "case with the feature against a source of another lineage (for the model: exact, bullet, mujoco, modal; "
        "not converged, baseline or bullet_native) or a stated figure; n/a where the feature does not apply to the "
        "engine. SKIPPED or UNPREDICTABLE checks judge nothing (coverage.csv).</p>\n" +
        table(coverage_matrix_header(matrix), rows, classes, kFirstCountColumn) + "</section>\n";
}

}  // namespace tramp::reports::html
