// The top of report.html: the verdict, the worst discrepancy, where the numbers came from, and
// the table of contents.
#include "reports/html_parts.hpp"
#include "reports/number_format.hpp"
#include "reports/summary.hpp"
#include "reports/svg.hpp"

namespace tramp::reports::html {

namespace {

std::string fact(const std::string& name, const std::string& value) {
    return "<dt>" + xml_escaped(name) + "</dt><dd>" + xml_escaped(value) + "</dd>\n";
}

// run_info's version of an engine library: "none" for a build without it; empty in the output of
// a tramp that predates the key.
std::string library_text(const RunData& data, const std::string& key, const std::string& option) {
    const std::string v = data.info_value(key);
    if (v.empty()) return "not recorded";
    return v == "none" ? "none (built with " + option + "=OFF)" : v;
}

}  // namespace

std::string summary_section(const RunData& data) {
    std::string s = "<section id=\"summary\">\n";
    // Failed jobs first: every check that needed them failed for that reason.
    if (!data.failures.empty()) {
        s += "<div class=\"verdict fail\">" + std::to_string(data.failures.size()) +
            (data.failures.size() == 1 ? " job stage failed" : " job stages failed") +
            " (failures.csv)</div>\n<ul class=\"failures\">\n";
        for (const auto& f : data.failures) s += "<li>" + xml_escaped(failure_line(f)) + "</li>\n";
        s += "</ul>\n";
    }
    if (!data.checks) {
        s += "<div class=\"verdict none\">No checks in this output: it was written by <code>tramp run</code>; "
             "<code>tramp validate</code> judges the checks.</div>\n";
    } else {
        const CheckTotals t = check_totals(*data.checks);
        std::string text = totals_line(t);
        if (t.missing > 0) text += " (" + std::to_string(t.missing) + " missing a value)";
        text += " — " + std::to_string(data.checks->size()) + " checks";
        s += std::string("<div class=\"verdict ") + (t.all_passed() ? "pass" : "fail") + "\">" + xml_escaped(text) +
            "</div>\n";
    }
    s += "<dl class=\"facts\">\n";
    if (data.checks) {
        const CheckRow* worst = worst_check(*data.checks);
        s += fact("worst discrepancy",
                  worst ? worst->id() + ": difference " + display_number(worst->difference) + " against tolerance " +
                          display_number(worst->tolerance) + " (" + worst->kind_text() + "), " +
                          display_number(*worst->ratio(), 3) + "× the tolerance, " + worst->status_text()
                        : "none (no check produced a difference)");
    }
    s += fact("Bullet version and build", library_text(data, "bullet_version", "TRAMP_WITH_BULLET"));
    s += fact("MuJoCo version", library_text(data, "mujoco_version", "TRAMP_WITH_MUJOCO"));
    s += fact("date (UTC)", data.info_value("date_utc"));
    s += fact("git commit", data.info_value("git_commit"));
    s += fact("command", data.info_value("command"));
    s += fact("output folder", data.out.string());
    s += fact("cases",
              std::to_string(data.cases.size()) + ", " + std::to_string(data.metrics.size()) + " metric values");
    return s + "</dl>\n</section>\n";
}

std::string contents_section(const RunData& data) {
    std::string s = "<nav>\n<h2>Contents</h2>\n<ul>\n<li><a href=\"#checks\">Checks</a></li>\n";
    if (!hard_case_rows(data).empty()) s += "<li><a href=\"#stability\">Stability on hard cases</a></li>\n";
    if (!data.coverage.empty()) s += "<li><a href=\"#coverage\">Coverage of the scene features</a></li>\n";
    if (!data.detectability.empty()) s += "<li><a href=\"#detectability\">Detectability</a></li>\n";
    for (std::size_t i = 0; i < data.cases.size(); ++i)
        s += "<li><a href=\"#" + case_anchor(i, data.cases[i].name) + "\">" + xml_escaped(data.cases[i].name) +
            "</a></li>\n";
    if (data.has_studies()) s += "<li><a href=\"#studies\">Studies</a></li>\n";
    return s + "</ul>\n</nav>\n";
}

}  // namespace tramp::reports::html
