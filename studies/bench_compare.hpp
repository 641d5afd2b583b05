// tramp bench --against OTHER: this binary's model against another tramp's on the benchmark's
// scenes, on the same machine in the same run (docs/cli.md, "tramp bench --against").
//
// Every timed run is a child process, `tramp bench --one-repeat`, of this binary (A) or of OTHER
// (B), so both start alike. Each round runs, per scene, A, B and A again (A′) one right after
// the other, the order rotated from round to round (A B A′, B A′ A, A′ A B) so a machine that
// slows down or speeds up within a round favours neither side. The pairs A/B give the ratio
// and its interval; the pairs A/A′ of the same rounds give the noise floor: how far a binary
// strays from itself on this machine at this time (tables/ratio_interval.hpp).
#pragma once

#include "core/input_error.hpp"
#include "runs/progress.hpp"
#include "studies/bench.hpp"
#include "tables/bench_tables.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace tramp {

// One scene of the model's benchmark: an n×n net, ball held above (contact 0) or pressed in (1).
struct BenchScene {
    int n = 0, contact = 0, threads = 1;
};

// The model's scenes of `tramp bench` for these sizes: contact 0 and 1, each thread count of
// model_bench_threads(n).
std::vector<BenchScene> model_bench_scenes(const std::vector<int>& sizes);

// The one-repeat mode, what each child runs: the best of kOneRepeatRuns runs of
// `node_steps` / kOneRepeatRuns node-steps each (the fastest is the least disturbed), timed by the
// process's CPU time (a busy machine's waits for a core are not the binary's speed), printed as
// the line "node_steps_per_second <value>": node-steps per CPU second of all threads.
inline constexpr int kOneRepeatRuns = 3;
double measure_one_repeat(const BenchScene& scene, long node_steps);
std::string one_repeat_line(double node_steps_per_second);

struct CompareOptions {
    std::filesystem::path other;  // the other tramp
    std::vector<int> sizes = BenchOptions{}.sizes;
    // Many short pairs rather than a few long ones: a burst of a neighbour's work spoils only the
    // pairs it starts or ends within, fewer the shorter a pair, and the median ignores them.
    int rounds = 30;  // pairs per scene: 30 give the interval [x_(10), x_(21)], 95.7% coverage
    long node_steps = 20'000'000;  // per child (about 0.08 s at 2.5e8 node-steps/s)
    Progress* progress = nullptr;  // told of every round of a scene
};

struct CompareResult {
    std::vector<BenchCompareRow> rows;  // one per scene
    std::vector<double> floors;  // each scene's noise floor, from its A/A′ pairs
    std::vector<double> this_speed;  // each scene's median node-steps/s of this binary's runs
};

// Checks that `other` is a file, executable, and answers the one-repeat mode with a figure;
// throws InputError "--against '<path>': <why>" otherwise.
void check_other_tramp(const std::filesystem::path& other);

// Runs the comparison (after check_other_tramp). Throws std::runtime_error when a child fails
// mid-run.
CompareResult compare_bench(const CompareOptions& options);

// The `slower` row with the lowest ratio, or without one the row with the lowest ratio (the first
// when several tie): a row whose interval is too wide for a verdict may have a lower ratio than a
// row found slower, and the summary names what made the run fail.
const BenchCompareRow& worst_row(const std::vector<BenchCompareRow>& rows);

}  // namespace tramp
