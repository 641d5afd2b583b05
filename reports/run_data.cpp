// load_run: gathers the tables of one output folder and finds every case that has a result.
#include "reports/run_data.hpp"

#include <algorithm>
#include <set>

namespace tramp::reports {

std::string RunData::info_value(const std::string& key, const std::string& fallback) const {
    const auto it = info.find(key);
    return it == info.end() || it->second.empty() ? fallback : it->second;
}

namespace {

namespace fs = std::filesystem;

// Engines with a ball.csv under OUT/<case>/: model and bullet first, then any other in name order.
std::vector<EngineRun> load_engine_runs(const fs::path& folder) {
    std::vector<std::string> engines;
    if (fs::is_directory(folder))
        for (const auto& entry : fs::directory_iterator(folder))
            if (fs::exists(entry.path() / "ball.csv")) engines.push_back(entry.path().filename().string());
    auto rank = [](const std::string& e) { return e == "model" ? 0 : e == "bullet" ? 1 : 2; };
    std::sort(engines.begin(), engines.end(), [&](const std::string& a, const std::string& b) {
        return rank(a) != rank(b) ? rank(a) < rank(b) : a < b;
    });
    std::vector<EngineRun> runs;
    for (const auto& engine : engines) {
        EngineRun run{engine, load_ball(folder / engine / "ball.csv"), {}};
        if (fs::exists(folder / engine / "snapshots.csv")) run.frames = load_snapshots(folder / engine / "snapshots.csv");
        runs.push_back(std::move(run));
    }
    return runs;
}

}  // namespace

RunData load_run(const fs::path& out) {
    RunData data;
    data.out = out;
    data.metrics = load_metric_values(out / "metrics.csv");
    if (fs::exists(out / "run_info.csv")) data.info = load_run_info(out / "run_info.csv");
    if (fs::exists(out / "checks.csv")) data.checks = load_check_outcomes(out / "checks.csv");
    if (fs::exists(out / "failures.csv")) data.failures = load_failures(out / "failures.csv");
    if (fs::exists(out / "cases" / "baseline.csv")) data.baseline = load_metric_values(out / "cases" / "baseline.csv");
    if (fs::exists(out / "work_precision.csv")) data.work_precision = load_work_precision(out / "work_precision.csv");
    if (fs::exists(out / "bench.csv")) data.bench = load_bench(out / "bench.csv");
    if (fs::exists(out / "stability_map.csv")) data.stability = load_stability(out / "stability_map.csv");

    std::optional<CaseLibrary> library;
    if (fs::exists(out / "cases" / "cases.csv") && fs::exists(out / "cases" / "scenes.csv"))
        library = load_cases(out / "cases");

    // The cases this run has results for, in the order they first appear.
    std::vector<std::string> names;
    std::set<std::string> seen;
    auto add = [&](const std::string& name) {
        if (seen.insert(name).second) names.push_back(name);
    };
    for (const auto& m : data.metrics) add(m.case_name);
    for (const auto& f : data.failures) add(f.case_name);
    if (data.checks)
        for (const auto& c : *data.checks) add(c.case_name);
    // cases.csv order reads better than completion order; unknown names keep theirs, at the end.
    if (library) {
        std::vector<std::string> ordered;
        for (const auto& c : library->cases)
            if (seen.count(c.name)) ordered.push_back(c.name);
        for (const auto& n : names)
            if (std::find(ordered.begin(), ordered.end(), n) == ordered.end()) ordered.push_back(n);
        names = std::move(ordered);
    }
    for (const auto& name : names) {
        CaseData c{name, std::nullopt, load_engine_runs(out / name)};
        if (library)
            for (const auto& spec : library->cases)
                if (spec.name == name) c.spec = spec;
        data.cases.push_back(std::move(c));
    }
    return data;
}

}  // namespace tramp::reports
