#include "studies/bench_compare.hpp"

#include "core/input_error.hpp"
#include "studies/child_process.hpp"
#include "tables/case_table.hpp"
#include "tables/csv.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace tramp {

std::vector<BenchScene> model_bench_scenes(const std::vector<int>& sizes) {
    std::vector<BenchScene> scenes;
    for (int n : sizes)
        for (int contact : {0, 1})
            for (int threads : model_bench_threads(n)) scenes.push_back({n, contact, threads});
    return scenes;
}

double measure_one_repeat(const BenchScene& scene, long node_steps) {
    BenchRow row{"model",       "symplectic_euler", scene.n,
                 scene.threads, scene.contact,      bench_steps(double(node_steps) / kOneRepeatRuns, scene.n),
                 INFINITY};
    BenchOptions options;
    options.process_cpu_time = true;
    for (int k = 0; k < kOneRepeatRuns; ++k) measure_once(row, options);
    return row.node_steps_per_second();
}

namespace {

constexpr const char* kFigureName = "node_steps_per_second";

std::vector<std::string> one_repeat_arguments(const BenchScene& scene, long node_steps) {
    return {"bench",        "--one-repeat",
            "--size",       std::to_string(scene.n),
            "--contact",    std::to_string(scene.contact),
            "--threads",    std::to_string(scene.threads),
            "--node-steps", std::to_string(node_steps)};
}

// The figure of a one-repeat child's stdout, or NaN when there is none.
double figure_of(const std::string& out) {
    std::istringstream in(out);
    std::string name;
    double value = NAN;
    if (!(in >> name >> value) || name != kFigureName || !(value > 0)) return NAN;
    return value;
}

std::string first_line(const std::string& text) { return text.substr(0, text.find('\n')); }

// One child's node-steps per second; throws naming the program and what it said.
double run_one_repeat(const std::filesystem::path& program, const BenchScene& scene, long node_steps) {
    const ChildOutcome o = run_child(program, one_repeat_arguments(scene, node_steps));
    const double figure = figure_of(o.out);
    if (o.status != 0 || std::isnan(figure))
        throw std::runtime_error(program.string() + " bench --one-repeat exited " + std::to_string(o.status) +
                                 " without a figure: " + csv::quoted_for_message(first_line(o.err + o.out)));
    return figure;
}

}  // namespace

std::string one_repeat_line(double node_steps_per_second) {
    return std::string(kFigureName) + " " + csv::format_number(node_steps_per_second);
}

void check_other_tramp(const std::filesystem::path& other) {
    const std::string named = "--against " + csv::quoted_for_message(other.string()) + ": ";
    std::error_code error;
    if (!std::filesystem::is_regular_file(other, error)) throw InputError(named + "no such file");
    if (access(other.c_str(), X_OK) != 0) throw InputError(named + "not executable");
    // The smallest net for the shortest run: a binary that answers this answers every scene.
    ChildOutcome o;
    try {
        o = run_child(other, one_repeat_arguments({3, 0, 1}, 1000));
    } catch (const std::exception& e) {
        throw InputError(named + e.what());
    }
    if (o.status != 0 || std::isnan(figure_of(o.out)))
        throw InputError(named + "has no `tramp bench --one-repeat` mode (it exited " + std::to_string(o.status) +
                         ": " + csv::quoted_for_message(first_line(o.err + o.out)) + ")");
}

CompareResult compare_bench(const CompareOptions& o) {
    const std::filesystem::path self = this_executable();
    const auto scenes = model_bench_scenes(o.sizes);
    // Per scene, the pair ratios A/B and A/A′, and every run of this binary.
    std::vector<std::vector<double>> against_other(scenes.size()), against_self(scenes.size()), own(scenes.size());
    expect_jobs(o.progress, o.rounds * static_cast<int>(scenes.size()));
    for (int round = 0; round < o.rounds; ++round)
        for (std::size_t s = 0; s < scenes.size(); ++s) {
            const BenchScene& scene = scenes[s];
            const ProgressJob shown(o.progress,
                                    "n = " + std::to_string(scene.n) + (scene.threads > 1 ? " 2 threads" : "") +
                                        (scene.contact ? " contact" : "") + " round " + std::to_string(round + 1));
            // 0: A, 1: B, 2: A′, run in the order of this round's rotation.
            static constexpr int kOrders[3][3] = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}};
            double speed[3] = {};
            for (int who : kOrders[round % 3])
                speed[who] = run_one_repeat(who == 1 ? o.other : self, scene, o.node_steps);
            against_other[s].push_back(speed[0] / speed[1]);
            against_self[s].push_back(speed[0] / speed[2]);
            own[s].insert(own[s].end(), {speed[0], speed[2]});
        }
    CompareResult result;
    for (std::size_t s = 0; s < scenes.size(); ++s) {
        BenchCompareRow row;
        row.n = scenes[s].n;
        row.contact = scenes[s].contact;
        row.threads = scenes[s].threads;
        row.speed = median_ratio_interval(against_other[s]);
        const double floor = noise_floor(median_ratio_interval(against_self[s]));
        row.verdict = speed_verdict(row.speed, floor);
        result.rows.push_back(row);
        result.floors.push_back(floor);
        result.this_speed.push_back(median(own[s]));
    }
    return result;
}

const BenchCompareRow& worst_row(const std::vector<BenchCompareRow>& rows) {
    return *std::min_element(rows.begin(), rows.end(), [](const auto& a, const auto& b) {
        const bool a_slower = a.verdict == SpeedVerdict::slower, b_slower = b.verdict == SpeedVerdict::slower;
        return a_slower != b_slower ? a_slower : a.speed.ratio < b.speed.ratio;
    });
}

}  // namespace tramp
