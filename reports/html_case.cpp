// One case's section of report.html: what the case is, the ball height, its replay and the scene, every
// metric by engine, and the checks on them.
#include "core/metric_families.hpp"
#include "reports/charts.hpp"
#include "reports/html_parts.hpp"
#include "reports/number_format.hpp"
#include "reports/replay.hpp"
#include "reports/summary.hpp"
#include "reports/svg.hpp"
#include "tables/csv.hpp"

namespace tramp::reports::html {

namespace {

std::string joined(const std::vector<std::string>& items) {
    const std::string s = csv::joined(items, ", ");
    return s.empty() ? "—" : s;
}

std::string facts(const CaseSpec& spec) {
    const Scene& scene = spec.scene;
    std::string nets;
    for (const auto& t : scene.trampolines)
        nets += (nets.empty() ? "" : "; ") + std::to_string(t.n) + "×" + std::to_string(t.n) + ", spacing " +
            display_number(t.spacing) + " m, theta_x " + display_number(t.theta_x) + " rad, centre (" +
            display_number(t.translation.x()) + ", " + display_number(t.translation.y()) + ", " +
            display_number(t.translation.z()) + ") m";
    std::string ball = "none";
    if (scene.ball)
        ball = display_number(scene.ball->mass) + " kg, radius " + display_number(scene.ball->radius) + " m, from (" +
            display_number(scene.ball->position.x()) + ", " + display_number(scene.ball->position.y()) + ", " +
            display_number(scene.ball->position.z()) + ") m, contact stiffness " +
            display_number(scene.ball->contact_stiffness) + " N/m";
    auto fact = [](const std::string& k, const std::string& v) {
        return "<dt>" + xml_escaped(k) + "</dt><dd>" + xml_escaped(v) + "</dd>\n";
    };
    return "<dl class=\"facts\">\n" +
        fact("scene",
             spec.scene_name + " (" + std::to_string(scene.trampolines.size()) +
                 (scene.trampolines.size() == 1 ? " trampoline)" : " trampolines)")) +
        fact("nets", nets) + fact("ball", ball) +
        fact("run",
             "dt " + display_number(spec.run.dt) + " s, duration " + display_number(spec.run.duration) + " s, " +
                 spec.run.integrator + ", gravity " + display_number(scene.gravity) + " m/s²") +
        fact("engines", joined(spec.engines)) + fact("tags", joined(spec.tags)) + "</dl>\n";
}

std::string metrics_table(const RunData& data, const std::string& name) {
    const MetricTable t = metric_table(data, name, true);
    if (t.metrics.empty()) return "<p>No metrics for this case in metrics.csv.</p>\n";
    std::vector<std::string> header = {"metric"};
    header.insert(header.end(), t.columns.begin(), t.columns.end());
    std::vector<std::vector<std::string>> rows;
    for (const auto& m : t.metrics) {
        std::vector<std::string> row = {m};
        for (const auto& c : t.columns) row.push_back(display_number(t.value(m, c)));
        rows.push_back(std::move(row));
    }
    return table(header, rows, {}, 1);
}

std::string checks_table(const RunData& data, const std::string& name) {
    const auto checks = checks_of(data, name);
    if (checks.empty()) return "";
    std::vector<std::vector<std::string>> rows;
    std::vector<std::string> classes;
    int passed = 0;
    for (const CheckRow* k : checks) {
        rows.push_back(check_row(*k, false));
        classes.push_back(k->passed() ? "pass" : k->unpredictable() ? "unpredictable" : "fail");
        passed += k->passed();
    }
    return "<h3>Checks: " + std::to_string(passed) + " of " + std::to_string(checks.size()) + " passed</h3>\n" +
        table(check_header(false), rows, classes, 4);
}

// The converged truth (truth.csv) and every engine's distance to it, with the horizon.
std::string truth_section(const RunData& data, const std::string& name) {
    const TruthTable t = truth_table(data, name);
    const auto rows_of_case = truth_of(data, name);
    if (rows_of_case.empty()) return "";
    std::string s = "<h3>Converged truth</h3>\n<p>";
    s += t.horizon ? "Predictable horizon: t = " + xml_escaped(display_number(*t.horizon, 4)) +
            " s. Metrics of that phase and later are not facts of the physics and are not judged."
                   : std::string("Every dynamic metric is predictable.");
    s += " rk4 with every contact kink located, Richardson-extrapolated over h, h/2, h/4; distance: relative for "
         "apex_k and contact_duration_k, absolute otherwise.</p>\n";
    std::vector<std::string> header = {"metric", "converged", "error estimate"};
    for (const auto& e : t.engines) header.push_back(e);
    std::vector<std::vector<std::string>> rows;
    for (const auto& r : t.rows) {
        std::vector<std::string> cells = {r.metric, display_number(r.value), display_number(r.error_estimate)};
        for (const auto& d : r.distances) cells.push_back(d ? display_number(*d, 3) : "—");
        rows.push_back(std::move(cells));
    }
    s += table(header, rows, {}, 1);
    std::vector<std::vector<std::string>> unpredictable;
    for (const TruthRow* r : rows_of_case)
        if (!r->predictable) unpredictable.push_back({r->metric, display_number(r->value), r->reason});
    if (!unpredictable.empty())
        s += "<details><summary>" + std::to_string(unpredictable.size()) + " unpredictable metrics</summary>\n" +
            table({"metric", "value at h/4", "why"}, unpredictable, {}, 1) + "</details>\n";
    return s;
}

// The predictable apex_k of the case's converged truth; past the horizon there is no truth to draw.
std::vector<ConvergedApex> converged_apexes(const RunData& data, const std::string& name) {
    std::vector<ConvergedApex> apexes;
    for (const TruthRow* r : truth_of(data, name)) {
        const auto m = parse_metric(r->metric);
        if (!r->predictable || !m || !m->is(MetricFamilyId::apex)) continue;
        apexes.push_back({m->index, r->value, r->error_estimate, r->phase_begin});
    }
    return apexes;
}

std::string figures(const RunData& data, const CaseData& c) {
    std::string s;
    // The height chart only for a case with a ball: without one, ball.csv holds zeros.
    const bool has_ball = !c.spec || c.spec->scene.ball.has_value();
    std::vector<HeightSeries> series;
    for (const auto& run : c.runs)
        if (!run.ball.empty()) series.push_back({run.engine, &run.ball, apex_values(data, c.name, run.engine)});
    if (has_ball && !series.empty())
        s += "<figure>\n" + height_chart(c.name, series, horizon_of(data, c.name), converged_apexes(data, c.name)) +
            "<figcaption>Ball centre height against time; shaded over each contact phase (contacts &gt; 0 in ball.csv, "
            "flights shorter than 0.05 s joined, as docs/metrics.md defines the phases); dots mark apex_k from "
            "metrics.csv (hover for values), black bars the converged apex_k of truth.csv with its error bar "
            "(± error estimate, usually thinner than the bar). Grey from the predictable horizon on (truth.csv), where "
            "the converged "
            "path depends on a 1e-9 m change of the start: no metric there is judged.</figcaption>\n</figure>\n";
    if (has_ball) s += replay_figure(c);
    if (c.spec || !c.runs.empty())
        s += "<figure>\n" + scene_chart(c) +
            "<figcaption>The nets and the ball at the snapshot moments (0, ¼, ½, ¾ and the end of the run), drawn to "
            "scale.</figcaption>\n</figure>\n";
    return s;
}

}  // namespace

// What the case is, then the pictures, then the numbers: the metrics and the checks on them.
std::string case_section(const RunData& data, std::size_t index) {
    const CaseData& c = data.cases[index];
    std::string s = "<section id=\"" + case_anchor(index, c.name) + "\">\n<h2>Case " + xml_escaped(c.name) + "</h2>\n";
    if (c.spec) {
        if (!c.spec->description.empty())
            s += "<p class=\"description\">" + xml_escaped(c.spec->description) + "</p>\n";
        s += facts(*c.spec);
    } else {
        s += "<p>This case is not in the copy of the case tables (OUT/cases), so only its results are shown.</p>\n";
    }
    s += figures(data, c);
    s += truth_section(data, c.name);
    s += "<h3>Metrics</h3>\n" + metrics_table(data, c.name);
    s += checks_table(data, c.name);
    return s + "</section>\n";
}

}  // namespace tramp::reports::html
