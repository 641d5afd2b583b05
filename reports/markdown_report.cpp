// report.md: the few lines a CI job summary or a pull request comment needs — the totals, the
// worst discrepancy, the failed checks, and every case's metrics side by side.
#include "reports/check_groups.hpp"
#include "reports/coverage_matrix.hpp"
#include "reports/number_format.hpp"
#include "reports/report.hpp"
#include "reports/summary.hpp"
#include "reports/what_broke.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace tramp::reports {

namespace {

// A table cell: pipes would split it and raw < > & could open HTML, which GitHub renders.
std::string cell(const std::string& text) {
    std::string out;
    for (const char c : text) {
        switch (c) {
            case '|':
                out += "\\|";
                break;
            case '<':
                out += "&lt;";
                break;
            case '>':
                out += "&gt;";
                break;
            case '&':
                out += "&amp;";
                break;
            case '\n':
            case '\r':
                out += ' ';
                break;
            default:
                out += c;
        }
    }
    return out;
}

std::string row(const std::vector<std::string>& cells) {
    std::string r = "|";
    // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) about " " + std::string.
    for (const auto& c : cells) {
        r += ' ';
        r += cell(c);
        r += " |";
    }
    return r + "\n";
}

std::string rule(std::size_t columns, std::size_t numeric_from) {
    std::string r = "|";
    for (std::size_t i = 0; i < columns; ++i) r += i >= numeric_from ? " ---: |" : " --- |";
    return r + "\n";
}

// The converged truth of a case and every engine's distance to it, and where the horizon is.
std::string truth_markdown(const RunData& data, const std::string& name) {
    const TruthTable t = truth_table(data, name);
    if (t.rows.empty()) return "";
    std::string md = "Distance of each engine to the converged truth. ";
    md += t.horizon ? "Predictable horizon: t = " + display_number(*t.horizon, 4) +
            " s; the metrics of later phases are not judged.\n\n"
                    : std::string("Every dynamic metric is predictable.\n\n");
    std::vector<std::string> header = {"metric", "converged", "± error"};
    for (const auto& e : t.engines) header.push_back(e + " distance");
    md += row(header) + rule(header.size(), 1);
    for (const auto& r : t.rows) {
        std::vector<std::string> cells = {r.metric, display_number(r.value), display_number(r.error_estimate)};
        for (const auto& d : r.distances) cells.push_back(d ? display_number(*d, 3) : "—");
        md += row(cells);
    }
    return md + "\n";
}

// What broke opens the summary: per suspect its paragraph, its most telling checks and where its
// ball first left the consensus's tube (the chart is in report.html).
std::string what_broke_section(const RunData& data) {
    if (data.diagnosis.empty()) return "";
    std::string md = "## What broke\n\n";
    for (const auto& v : what_broke(data)) {
        md += cell(v.paragraph) + "\n\n";
        for (const auto* c : v.telling)
            md += "- " + cell(c->id()) + ": " + display_number(*c->ratio(), 3) + "× the tolerance\n";
        if (v.parting)
            md += std::string(v.telling.empty() ? "" : "\n") + "In " + cell(v.parting->case_name) + " " +
                cell(v.parting->suspect_engine) + "'s ball " +
                (v.parting->parted ? "leaves " + cell(v.parting->consensus_engine) + "'s by more than " +
                         display_number(v.parting->tube, 3) + " m at t = " + display_number(*v.parting->parted, 4) +
                         " s"
                                   : "stays within " + display_number(v.parting->tube, 3) + " m of " +
                         cell(v.parting->consensus_engine) + "'s") +
                (v.parting->horizon ? " (predictable up to " + display_number(*v.parting->horizon, 4) + " s)" : "") +
                ".\n";
        md += "\n";
    }
    return md;
}

// Failed jobs first: every check that needed them failed for that reason.
std::string failures_headline(const RunData& data) {
    if (data.failures.empty()) return "";
    std::string md = "❌ **" + std::to_string(data.failures.size()) +
        (data.failures.size() == 1 ? " job stage failed" : " job stages failed") + "** (failures.csv):\n\n";
    for (const auto& f : data.failures) md += "- " + cell(failure_line(f)) + "\n";
    return md + "\n";
}

std::string totals_headline(const RunData& data) {
    if (!data.checks) return "No checks in this output (written by `tramp run`).\n\n";
    const CheckTotals t = check_totals(*data.checks);
    std::string md = std::string(t.all_passed() ? "✅" : "❌") + " **" + totals_line(t) + "**" +
        (t.missing ? " (" + std::to_string(t.missing) + " missing a value)" : "") + " of " +
        std::to_string(data.checks->size()) + " checks\n\n";
    if (const CheckRow* worst = worst_check(*data.checks))
        md += "Worst discrepancy: " + cell(worst->id()) + " — difference " + display_number(worst->difference) +
            " against tolerance " + display_number(worst->tolerance) + " (" + cell(worst->kind_text()) + "), " +
            display_number(*worst->ratio(), 3) + "× the tolerance (" + cell(worst->status_text()) + ")\n\n";
    return md;
}

std::string versions_line(const RunData& data) {
    // bullet_version names itself ("Bullet 3.24 (float64)"), or is "none" for a build without it.
    const std::string bullet = data.info_value("bullet_version");
    const std::string mujoco = data.info_value("mujoco_version");  // likewise "MuJoCo 2.2.2"
    return (bullet == "none" ? std::string("built without Bullet") : cell(bullet)) + " · " +
        (mujoco.empty() ? std::string()
                        : (mujoco == "none" ? std::string("built without MuJoCo") : cell(mujoco)) + " · ") +
        cell(data.info_value("date_utc")) + " · commit " + cell(data.info_value("git_commit")) + " · " +
        std::to_string(data.cases.size()) + " cases\n\n";
}

// A broken commit can fail every check: the summary lists this many rows of a table, the page all.
constexpr std::size_t kMaxRows = 60;

std::string more_rows(std::size_t rows) {
    return rows > kMaxRows ? "\n… and " + std::to_string(rows - kMaxRows) + " more in report.html.\n" : std::string();
}

// Validation first, regression collapsed per case: a few lines per case however many checks.
std::string grouped_checks_section(const RunData& data) {
    if (!data.checks || data.checks->empty()) return "";
    std::string md = "## Checks by kind\n\n" + row(check_line_header()) + rule(check_line_header().size(), 3);
    // Every case keeps its collapsed lines (two at most); the checks that did not pass, listed
    // one by one, are what a broken commit multiplies.
    std::size_t alone = 0, left_out = 0;
    for (const auto& line : grouped_checks(*data.checks)) {
        if (!line.collapsed() && !line.check->passed() && alone++ >= kMaxRows) {
            ++left_out;
            continue;
        }
        md += row(check_line_cells(line));
    }
    return md + (left_out ? "\n… and " + std::to_string(left_out) + " more that did not pass in report.html.\n" : "") +
        "\n";
}

std::string failed_checks_section(const RunData& data) {
    if (!data.checks) return "";
    std::vector<const CheckRow*> failed;
    for (const auto& c : *data.checks)
        if (fails_validation(c.status)) failed.push_back(&c);
    std::string md = "## Failed checks\n\n";
    if (failed.empty()) return md + "None.\n\n";
    md += row({"check", "kind", "status", "reference value", "candidate value", "difference", "tolerance",
               "difference / tolerance", "reason"});
    md += rule(9, 3);
    for (std::size_t i = 0; i < std::min(failed.size(), kMaxRows); ++i) {
        const CheckRow* c = failed[i];
        std::vector<std::string> cells = {c->id(), c->regression() ? "regression" : "validation", c->status_text()};
        for (auto& value : check_value_cells(*c)) cells.push_back(std::move(value));
        md += row(cells);
    }
    return md + more_rows(failed.size()) + "\n";
}

// Which scene features the checks judge, per engine; the unjudged ones flagged with their reason.
std::string coverage_section(const RunData& data) {
    if (data.coverage.empty()) return "";
    const auto matrix = coverage_matrix(data.coverage);
    const auto unjudged =
        std::count_if(matrix.rows.begin(), matrix.rows.end(), [](const auto& r) { return !r.judged(); });
    std::string md = "## Coverage of the scene features\n\n" + std::to_string(unjudged) + " of " +
        std::to_string(matrix.rows.size()) +
        " features unjudged for an engine they apply to, against a source of another lineage or a stated "
        "figure (coverage.csv).\n\n";
    const auto header = coverage_matrix_header(matrix);
    md += row(header) + rule(header.size(), kFirstCountColumn);
    for (const auto& r : matrix.rows) {
        auto cells = coverage_matrix_cells(r);
        if (!r.judged()) cells.front() = "⚠ " + cells.front();
        md += row(cells);
    }
    return md + "\n";
}

std::string stability_section(const RunData& data) {
    const auto hard = hard_case_rows(data);
    if (hard.empty()) return "";
    std::string md = "## Stability on hard cases\n\n";
    md += row({"case", "expected", "happened", "max_energy_gain", "largest stable dt / dt", "estimate / dt"}) +
        rule(6, 3);
    for (const auto& r : hard)
        md += row({r.case_name, r.expected, r.happened, display_number(r.energy_gain, 3),
                   r.margin ? "×" + display_number(*r.margin, 3) : "—",
                   r.estimate_margin ? "×" + display_number(*r.estimate_margin, 3) : "—"});
    return md + "\n";
}

// tramp detect's table: the suite's resolution per parameter.
std::string detectability_section(const RunData& data) {
    if (data.detectability.empty()) return "";
    std::string md =
        "## Detectability\n\nThe smallest relative change of each parameter, in the model alone, that "
        "fails a validation check (`tramp detect`).\n\n" +
        row({"parameter", "smallest relative change", "first check that failed"}) + rule(3, 1);
    for (const auto& r : data.detectability)
        md += row({r.parameter, r.smallest_relative_change ? display_number(*r.smallest_relative_change, 2) : "none",
                   r.check});
    return md + "\n";
}

// The engine comparison in numbers (the charts are in report.html): per engine and integrator
// its finest dt, what it cost per simulated second and how far it came from the converged value.
std::string engine_comparison_section(const RunData& data) {
    const auto chosen = comparison_case(data);
    if (!chosen) return "";
    std::vector<std::pair<std::string, std::string>> schemes;
    for (const auto& p : data.work_precision)
        if (p.case_name == chosen->name &&
            std::find(schemes.begin(), schemes.end(), std::pair{p.engine, p.integrator}) == schemes.end())
            schemes.emplace_back(p.engine, p.integrator);
    std::string md = "## Engines compared on " + cell(chosen->name) +
        "\n\nAt each engine's and integrator's finest dt of "
        "work_precision.csv: integration CPU time per simulated second, and the relative error against "
        "the converged value.\n\n";
    md += row({"engine", "integrator", "dt", "CPU s / simulated s", "apex_1 error", "contact_duration_1 error",
               "contact_duration_2 error"}) +
        rule(7, 2);
    for (const auto& [engine, integrator] : schemes) {
        double dt = INFINITY, cpu = 0;
        std::map<std::string, double> error;
        for (const auto& p : data.work_precision)
            if (p.case_name == chosen->name && p.engine == engine && p.integrator == integrator && p.dt <= dt) {
                if (p.dt < dt) error.clear();
                dt = p.dt, cpu = p.cpu_seconds, error[p.metric] = p.error;
            }
        auto shown = [&](const char* m) { return error.count(m) ? display_number(error[m], 3) : std::string("—"); };
        md += row({engine, integrator, display_number(dt), display_number(cpu / chosen->duration, 3), shown("apex_1"),
                   shown("contact_duration_1"), shown("contact_duration_2")});
    }
    return md + "\n";
}

// Per case its truth, and its metrics side by side unless `with_metric_tables` is false (the
// budget below).
std::string metrics_section(const RunData& data, bool with_metric_tables) {
    std::string md = "## Metrics by case\n\n";
    for (const auto& c : data.cases) {
        const MetricTable t = metric_table(data, c.name, false);
        md += "### " + cell(c.name) + "\n\n";
        md += truth_markdown(data, c.name);
        if (!with_metric_tables) continue;
        if (t.metrics.empty()) {
            md += "No metrics.\n\n";
            continue;
        }
        std::vector<std::string> header = {"metric"};
        header.insert(header.end(), t.columns.begin(), t.columns.end());
        md += row(header) + rule(header.size(), 1);
        for (const auto& m : t.metrics) {
            std::vector<std::string> r = {m};
            for (const auto& col : t.columns) r.push_back(display_number(t.value(m, col)));
            md += row(r);
        }
        md += "\n";
    }
    return md;
}

}  // namespace

// A GitHub job summary takes at most 1 MiB per step and is meant to be read at a glance; the
// project's budget is 64 KB. The metric tables are the bulk and are all in report.html.
constexpr std::size_t kMarkdownBudget = 60 * 1024;

std::string render_markdown(const RunData& data) {
    const std::string head = "# trampoline-validate report\n\n" + what_broke_section(data) + failures_headline(data) +
        totals_headline(data) + versions_line(data) + grouped_checks_section(data) + failed_checks_section(data) +
        stability_section(data) + coverage_section(data) + detectability_section(data) +
        engine_comparison_section(data);
    const std::string tail = "Charts and every check: report.html in the same folder.\n";
    const std::string full = metrics_section(data, true);
    if (head.size() + full.size() + tail.size() <= kMarkdownBudget) return head + full + tail;
    return head + metrics_section(data, false) +
        "The metric tables of every case are left out here to keep this summary under 64 KB; report.html has "
        "them.\n\n" +
        tail;
}

}  // namespace tramp::reports
