// tramp bench --against and --one-repeat: the same-machine A/B comparison of the model's speed.
#include "app/bench_modes.hpp"
#include "app/progress.hpp"
#include "runs/machine_info.hpp"
#include "runs/run_info.hpp"
#include "runs/runner.hpp"
#include "tables/output_paths.hpp"

#include <cstdio>
#include <filesystem>

namespace tramp::app {

namespace {

std::string scene_name(const BenchCompareRow& r) {
    return r.engine + " n = " + std::to_string(r.n) + " contact " + std::to_string(r.contact) + " threads " +
        std::to_string(r.threads);
}

// This run's rows after those the folder's history already holds.
std::vector<BenchHistoryRow> extended_history(const std::filesystem::path& path, const CompareResult& result,
                                              double load) {
    std::vector<BenchHistoryRow> history;
    if (std::filesystem::exists(path)) history = read_bench_history(path);
    const RunInfo info = current_run_info("");
    const std::string cpu = cpu_model();
    for (std::size_t s = 0; s < result.rows.size(); ++s) {
        const auto& r = result.rows[s];
        history.push_back(
            {info.git_commit, info.date_utc, r.engine, r.n, r.contact, r.threads, result.this_speed[s], cpu, load});
    }
    return history;
}

}  // namespace

int run_bench_against(const std::string& out, const CompareOptions& options) {
    prepare_output_folder(out);
    check_other_tramp(options.other);
    const auto history_path = output_path(out, {"bench_history.csv"});
    // A damaged history is bad input, found before minutes of measuring.
    if (std::filesystem::exists(history_path)) read_bench_history(history_path);
    const double load = load_average();
    std::printf(
        "this/other node-steps/s: median of %d adjacent pairs per scene, 95%% interval from their order "
        "statistics; noise floor from this binary against itself in the same rounds; load %.2f\n",
        options.rounds, load);
    ProgressLine progress;
    CompareOptions run = options;
    run.progress = &progress;
    const CompareResult result = compare_bench(run);
    progress.finish();
    std::printf("%-6s %5s %7s %7s %7s %7s %7s %7s  %s\n", "engine", "n", "contact", "threads", "ratio", "low", "high",
                "floor", "verdict");
    int slower = 0;
    for (std::size_t s = 0; s < result.rows.size(); ++s) {
        const auto& r = result.rows[s];
        slower += r.verdict == SpeedVerdict::slower;
        std::printf("%-6s %5d %7d %7d %7.3f %7.3f %7.3f %7.3f  %s\n", r.engine.c_str(), r.n, r.contact, r.threads,
                    r.speed.ratio, r.speed.low, r.speed.high, result.floors[s], verdict_name(r.verdict));
    }
    write_bench_compare(output_path(out, {"bench_compare.csv"}), result.rows);
    write_bench_history(history_path, extended_history(history_path, result, load));
    const auto& worst = worst_row(result.rows);
    const std::size_t w = static_cast<std::size_t>(&worst - result.rows.data());
    std::printf("%d of %zu scenes slower; worst: %s, this/other %.3f (%.3f to %.3f), noise floor %.3f: %s\n", slower,
                result.rows.size(), scene_name(worst).c_str(), worst.speed.ratio, worst.speed.low, worst.speed.high,
                result.floors[w], verdict_name(worst.verdict));
    return slower > 0 ? 1 : 0;
}

int run_bench_one_repeat(const BenchScene& scene, long node_steps) {
    std::printf("%s\n", one_repeat_line(measure_one_repeat(scene, node_steps)).c_str());
    return 0;
}

}  // namespace tramp::app
