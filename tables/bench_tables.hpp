// The tables of `tramp bench --against` (docs/cli.md): OUT/bench_compare.csv, this binary's
// speed against another's with its interval and verdict, and OUT/bench_history.csv, one row per
// commit and scene of this binary's speed. Each is written and read here alone; `tramp report`
// draws the history through read_bench_history.
#pragma once

#include "core/input_error.hpp"
#include "tables/ratio_interval.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace tramp {

// One scene's comparison: ratio = this binary's node-steps/s over the other's.
struct BenchCompareRow {
    std::string engine = "model";
    int n = 0, contact = 0, threads = 1;
    RatioInterval speed;
    SpeedVerdict verdict = SpeedVerdict::same;
};

void write_bench_compare(const std::filesystem::path& path, const std::vector<BenchCompareRow>& rows);
// Throws InputError naming file, line and column for a missing column or a bad cell.
std::vector<BenchCompareRow> read_bench_compare(const std::filesystem::path& path);

// One commit's speed on one scene, with the machine it was measured on.
struct BenchHistoryRow {
    std::string commit, date;  // git describe of the source tree; ISO 8601 UTC
    std::string engine = "model";
    int n = 0, contact = 0, threads = 1;
    double node_steps_per_second = 0;
    std::string cpu_model;  // /proc/cpuinfo's "model name"
    double load = 0;  // the 1-minute load average when the measurement started
};

void write_bench_history(const std::filesystem::path& path, const std::vector<BenchHistoryRow>& rows);
// Throws InputError naming file, line and column for a missing column or a bad cell.
std::vector<BenchHistoryRow> read_bench_history(const std::filesystem::path& path);

}  // namespace tramp
