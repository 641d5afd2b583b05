// load_run: gathers the tables of one output folder and finds every case that has a result; run_info.csv.
#include "reports/run_data.hpp"

#include "core/engine_names.hpp"
#include "core/identifier.hpp"
#include "tables/output_paths.hpp"
#include "tables/table_reader.hpp"

#include <algorithm>
#include <set>

namespace tramp::reports {

std::string RunData::info_value(const std::string& key, const std::string& fallback) const {
    const auto it = info.find(key);
    return it == info.end() || it->second.empty() ? fallback : it->second;
}

std::map<std::string, std::string> load_run_info(const std::filesystem::path& path) {
    const TableReader t(path, {"key", "value"});
    std::map<std::string, std::string> info;
    for (std::size_t i = 0; i < t.size(); ++i) info[t.text(i, "key")] = t.text(i, "value");
    return info;
}

namespace {

namespace fs = std::filesystem;

// Engines with a ball.csv under OUT/<case>/, in core/engine_names.hpp's order, then any other in
// name order. A folder whose name is not an identifier was not written by tramp and is not looked
// into.
std::vector<EngineRun> load_engine_runs(const fs::path& out, const std::string& case_name) {
    std::vector<std::string> engines;
    const fs::path folder = output_path(out, {case_name});
    if (fs::is_directory(folder))
        for (const auto& entry : fs::directory_iterator(folder)) {
            const std::string engine = entry.path().filename().string();
            if (is_identifier(engine) && fs::exists(output_path(out, {case_name, engine, "ball.csv"})))
                engines.push_back(engine);
        }
    std::sort(engines.begin(), engines.end(), [](const std::string& a, const std::string& b) {
        return engine_rank(a) != engine_rank(b) ? engine_rank(a) < engine_rank(b) : a < b;
    });
    std::vector<EngineRun> runs;
    for (const auto& engine : engines) {
        EngineRun run{engine, load_ball(output_path(out, {case_name, engine, "ball.csv"})), {}, {}};
        const fs::path snapshots = output_path(out, {case_name, engine, "snapshots.csv"});
        if (fs::exists(snapshots)) run.frames = load_snapshots(snapshots);
        const fs::path replay = output_path(out, {case_name, engine, "replay.csv"});
        if (fs::exists(replay)) run.replay = load_replay(replay);
        runs.push_back(std::move(run));
    }
    return runs;
}

}  // namespace

RunData load_run(const fs::path& out) {
    RunData data;
    data.out = out;
    // An optional table's path when the table is there.
    auto present = [&](std::initializer_list<std::string_view> parts) -> std::optional<fs::path> {
        fs::path path = output_path(out, parts);
        if (!fs::exists(path)) return std::nullopt;
        return path;
    };
    data.metrics = read_metrics(output_path(out, {"metrics.csv"}));
    if (const auto p = present({"run_info.csv"})) data.info = load_run_info(*p);
    if (const auto p = present({"checks.csv"})) data.checks = read_check_rows(*p);
    if (const auto p = present({"failures.csv"})) data.failures = read_failures(*p);
    if (const auto p = present({"cases", "baseline.csv"})) data.baseline = read_metrics(*p);
    if (const auto p = present({"truth.csv"})) data.truth = read_truth(*p);
    if (const auto p = present({"coverage.csv"})) data.coverage = read_coverage(*p);
    if (const auto p = present({"diagnosis.csv"})) data.diagnosis = load_diagnosis(*p);
    if (const auto p = present({"work_precision.csv"})) data.work_precision = read_work_precision(*p);
    if (const auto p = present({"bench.csv"})) data.bench = read_bench(*p);
    if (const auto p = present({"bench_compare.csv"})) data.bench_compare = read_bench_compare(*p);
    if (const auto p = present({"bench_history.csv"})) data.bench_history = read_bench_history(*p);
    if (const auto p = present({"stability_map.csv"})) data.stability = read_stability_map(*p);
    if (const auto p = present({"detectability.csv"})) data.detectability = read_detectability(*p);

    std::optional<CaseLibrary> library;
    if (present({"cases", "cases.csv"}) && present({"cases", "scenes.csv"}))
        library = load_cases(output_path(out, {"cases"}));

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
        CaseData c{name, std::nullopt, load_engine_runs(out, name)};
        if (library)
            for (const auto& spec : library->cases)
                if (spec.name == name) c.spec = spec;
        data.cases.push_back(std::move(c));
    }
    return data;
}

}  // namespace tramp::reports
