// The optional studies of report.html: work precision, benchmark and stability map, each only
// when its table is in OUT.
#include "reports/charts.hpp"
#include "reports/html_parts.hpp"
#include "reports/number_format.hpp"
#include "reports/summary.hpp"
#include "reports/svg.hpp"

#include <algorithm>

namespace tramp::reports::html {

namespace {

std::string engine_comparison(const RunData& data) {
    const auto chosen = comparison_case(data);
    if (!chosen) return "";
    const std::string& name = chosen->name;
    const double duration = chosen->duration;
    std::vector<std::string> engines;
    for (const auto& p : data.work_precision)
        if (p.case_name == name && std::find(engines.begin(), engines.end(), p.engine) == engines.end())
            engines.push_back(p.engine);
    std::string joined;
    for (const auto& e : engines) joined += (joined.empty() ? "" : ", ") + e;
    std::string s = "<h3 id=\"engine-comparison\">Engines compared (work_precision.csv)</h3>\n";
    for (const char* metric : {"apex_1", "contact_duration_1", "contact_duration_2"})
        s += "<figure>\n" + engine_comparison_chart(name, metric, data.work_precision, duration) +
            "<figcaption>After Erez, Tassa and Todorov (ICRA 2015): for each engine and integrator over its dt ladder, "
            "the CPU time of the integration per simulated second (" +
            xml_escaped(name) + " lasts " + xml_escaped(display_number(duration)) +
            " s) against the relative error of " + metric +
            " versus the converged value; lower left is better. Engines swept: " + xml_escaped(joined) +
            ".</figcaption>\n</figure>\n";
    return s;
}

// tramp bench --against: this binary against another, and this binary's speed commit by commit.
std::string bench_against(const RunData& data) {
    std::string s;
    if (!data.bench_compare.empty()) {
        std::vector<std::vector<std::string>> rows;
        for (const auto& r : data.bench_compare)
            rows.push_back({r.engine, std::to_string(r.n), std::to_string(r.contact), std::to_string(r.threads),
                            display_number(r.speed.ratio, 4), display_number(r.speed.low, 4),
                            display_number(r.speed.high, 4), verdict_name(r.verdict)});
        s += "<h3>Speed against the other tramp (bench_compare.csv)</h3>\n" +
            table({"engine", "n", "contact", "threads", "ratio", "low", "high", "verdict"}, rows, {}, 1) +
            "<p>ratio: this binary's node-steps per second over the other's, the median of adjacent pairs of runs; "
            "low–high its 95% interval. A slowdown smaller than the noise floor or than 5% is not seen.</p>\n";
    }
    if (!data.bench_history.empty()) {
        s += "<h3>Speed per commit (bench_history.csv)</h3>\n<figure>\n" + bench_history_chart(data.bench_history) +
            "<figcaption>Node-steps per second of the model's steps alone, each commit measured on whichever machine "
            "ran it (the table names it and its load): compare neighbouring commits of one machine.</figcaption>\n"
            "</figure>\n";
        std::vector<std::string> commits;
        std::vector<std::vector<std::string>> rows;
        for (const auto& r : data.bench_history)
            if (std::find(commits.begin(), commits.end(), r.commit) == commits.end()) {
                rows.push_back(
                    {std::to_string(commits.size()), r.commit, r.date, r.cpu_model, display_number(r.load, 3)});
                commits.push_back(r.commit);
            }
        s += table({"number", "commit", "date", "cpu_model", "load"}, rows);
    }
    return s;
}

}  // namespace

std::string studies_section(const RunData& data) {
    if (!data.has_studies()) return "";
    std::string s = "<section id=\"studies\">\n<h2>Studies</h2>\n";
    if (!data.work_precision.empty()) {
        s += engine_comparison(data);
        s += "<h3>Work–precision (work_precision.csv)</h3>\n";
        std::vector<std::string> cases;
        for (const auto& p : data.work_precision)
            if (std::find(cases.begin(), cases.end(), p.case_name) == cases.end()) cases.push_back(p.case_name);
        for (const auto& c : cases)
            s += "<figure>\n" + work_precision_chart(c, data.work_precision) +
                "<figcaption>Relative error against the converged reference versus the CPU time of the integration "
                "alone (cpu_seconds; observing the run is not counted) for case " +
                xml_escaped(c) + "; lower left is better.</figcaption>\n</figure>\n";
    }
    if (!data.bench.empty())
        s += "<h3>Benchmark (bench.csv)</h3>\n<figure>\n" + bench_chart(data.bench) +
            "<figcaption>Node-steps per second of the steps alone (integration, nothing observed) against the number "
            "of "
            "nodes per net; flat lines scale "
            "linearly.</figcaption>\n</figure>\n";
    s += bench_against(data);
    if (!data.stability.empty()) {
        s += "<h3>Stability map (stability_map.csv)</h3>\n<figure>\n" + stability_chart(data.stability) +
            "<figcaption>Largest time step that stayed stable (solid) and the integrator's estimate "
            "(dashed) against the contact stiffness; the estimate should stay below the solid line.</figcaption>\n"
            "</figure>\n";
        // Measured over estimate, per case and integrator: below 1 the estimate would be unsafe.
        std::vector<std::string> cases, integrators;
        for (const auto& p : data.stability) {
            if (std::find(cases.begin(), cases.end(), p.case_name) == cases.end()) cases.push_back(p.case_name);
            if (std::find(integrators.begin(), integrators.end(), p.integrator) == integrators.end())
                integrators.push_back(p.integrator);
        }
        std::vector<std::string> header = {"case"};
        header.insert(header.end(), integrators.begin(), integrators.end());
        std::vector<std::vector<std::string>> rows;
        std::vector<std::string> classes;
        for (const auto& c : cases) {
            std::vector<std::string> row = {c};
            bool unsafe = false;
            for (const auto& i : integrators) {
                std::string cell = "—";
                for (const auto& p : data.stability)
                    if (p.case_name == c && p.integrator == i) {
                        cell = (p.capped ? "≥ " : "") + display_number(p.ratio(), 3);
                        unsafe = unsafe || p.ratio() < 1;
                    }
                row.push_back(cell);
            }
            rows.push_back(std::move(row));
            classes.push_back(unsafe ? "fail" : "");
        }
        s += "<p>Largest stable dt over the estimate, per case and integrator (≥: still stable at the largest dt "
             "tried). Above 1 the estimate is safe; the larger, the more conservative.</p>\n" +
            table(header, rows, classes, 1);
    }
    return s + "</section>\n";
}

}  // namespace tramp::reports::html
