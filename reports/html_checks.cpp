// The checks section of report.html: the grouped checks (validation first, then regression
// collapsed per case) as bars and as a table; each case's section lists its own checks in full.
#include "reports/charts.hpp"
#include "reports/html_parts.hpp"
#include "reports/number_format.hpp"
#include "reports/summary.hpp"
#include "reports/svg.hpp"

namespace tramp::reports::html {

std::vector<std::string> check_row(const CheckRow& c, bool with_case) {
    std::vector<std::string> row = {c.status_text(), c.case_name, c.metric, c.reference, c.candidate};
    for (auto& value : check_value_cells(c)) row.push_back(std::move(value));
    if (!with_case) row.erase(row.begin() + 1);
    return row;
}

std::vector<std::string> check_header(bool with_case) {
    std::vector<std::string> header = {"status",          "case",
                                       "metric",          "reference",
                                       "candidate",       "reference value",
                                       "candidate value", "difference",
                                       "tolerance",       "difference / tolerance",
                                       "reason"};
    if (!with_case) header.erase(header.begin() + 1);
    return header;
}

std::string checks_section(const RunData& data) {
    std::string s = "<section id=\"checks\">\n<h2>Checks</h2>\n";
    if (!data.checks)
        return s + "<p>This output has no checks.csv (run <code>tramp validate</code>).</p>\n</section>\n";
    if (data.checks->empty()) return s + "<p>checks.csv lists no checks.</p>\n</section>\n";
    const std::vector<CheckLine> lines = grouped_checks(*data.checks);
    s += "<figure>\n" + checks_chart(lines) +
        "<figcaption>Validation checks (against exact, converged or another engine) first: per case its worst "
        "check and every other one that did not pass. Then regression checks (against baseline): one line per case "
        "standing for all its passing ones (the worst of them drawn), and every one that did not pass by itself. "
        "Each bar is the difference divided by the tolerance, on a log scale: a check passes to the left of the "
        "dashed line at 1. A relative check (rel) divides the difference by the reference's magnitude first. "
        "Differences of exactly 0 sit at the left edge.</figcaption>\n</figure>\n";
    std::vector<std::vector<std::string>> rows;
    std::vector<std::string> classes;
    for (const auto& line : lines) {
        rows.push_back(check_line_cells(line));
        const CheckRow& c = *line.check;
        classes.push_back(c.passed()                                             ? "pass"
                              : fails_validation(c.status) && !c.unpredictable() ? "fail"
                                                                                 : "unpredictable");
    }
    return s + "<h3>Checks by kind</h3>\n" + table(check_line_header(), rows, classes, 3) + "</section>\n";
}

std::string stability_section(const RunData& data) {
    const auto rows = hard_case_rows(data);
    if (rows.empty()) return "";
    std::vector<std::vector<std::string>> cells;
    std::vector<std::string> classes;
    for (const auto& r : rows) {
        cells.push_back({r.case_name, r.expected, r.happened, display_number(r.energy_gain, 3),
                         r.margin ? "×" + display_number(*r.margin, 3) : "—",
                         r.estimate_margin ? "×" + display_number(*r.estimate_margin, 3) : "—"});
        classes.push_back(r.as_expected ? "pass" : "fail");
    }
    return "<section id=\"stability\">\n<h2>Stability on hard cases</h2>\n"
           "<p>Every case tagged <code>hard</code>: what its checks in checks.csv expect, what the model did, its "
           "largest energy gain, and the stability map's margins: the largest stable dt (tramp sweep, "
           "stability_map.csv) and the estimate the model enforces, each over the case's dt.</p>\n" +
        table({"case", "expected", "happened", "max_energy_gain", "largest stable dt / dt", "estimate / dt"}, cells,
              classes, 3) +
        "</section>\n";
}

}  // namespace tramp::reports::html
