// tramp bench: node-steps per second of every dynamic engine of core/engine_names.hpp's table (the
// model, `bullet`, the penalty ball, `bullet_native`, Bullet's own contact, `mujoco`) on the same
// scenes and dt, n = 7, 31, 71, 101, 301 and, for the model alone, 1001, the net kept the seed's
// 6 m square (spacing 6/(n − 1)), the ball held either 5 m above the net (contact 0) or pressed
// 5 cm into its centre (contact 1). Steps are timed through Engine::advance (the model's row sweep
// fuses two steps per pass over the net), the model's on one thread and, from n = 301, on two.
#pragma once

#include "core/scene.hpp"
#include "runs/progress.hpp"
#include "tables/bench_speed_table.hpp"

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace tramp {

// The benchmark scene: one n×n net keeping the seed's 6 m square (spacing 6/(n − 1)), the ball,
// if any, held (released far in the future) so every measured step sees the same situation.
enum class BenchBall { none, above, in_contact };  // above: 5 m over the net; in_contact: pressed 5 cm in
Scene bench_scene(int n, BenchBall ball);

// Larger nets are measured on the model alone.
inline constexpr int kLargestReferenceNet = 301;

struct BenchOptions {
    std::vector<int> sizes = {7, 31, 71, 101, 301, 1001};
    double dt = 1e-4;  // s, stable for every size and both engines
    double model_node_steps = 1e8;  // work per model measurement (about 0.5 s)
    double reference_node_steps = 3e6;  // per Bullet or MuJoCo engine: ~100× slower per node-step
    int repeats = 5;  // best of: the machine is shared, noise only slows a run
    // The model timed by the process's CPU time instead of the wall clock (`seconds` is then CPU
    // seconds of every thread): what `tramp bench --against` compares, so that waiting for a core
    // of a busy machine is not counted.
    bool process_cpu_time = false;
    bool with_bullet = true;
    bool with_mujoco = true;
    Progress* progress = nullptr;  // told of every measurement (a row's repeat)
};

// The thread counts the model is measured on at size n: 1, and 2 from n = 301.
std::vector<int> model_bench_threads(int n);

// Steps that make `node_steps` node-steps on an n×n net (at least 10).
long bench_steps(double node_steps, int n);

// One timed run of `row.steps` steps of `row.engine` on `row`'s scene (n, contact, threads) at
// `options.dt`; `row.seconds` keeps the fastest of the runs so far.
void measure_once(BenchRow& row, const BenchOptions& options);

std::vector<BenchRow> run_bench(const BenchOptions& options, const std::function<void(const BenchRow&)>& on_row = {});

// What the rows say against the speed targets, one line each: node-steps per second at n = 101
// without contact (2.5e8), the model against Bullet (`bullet`) per node-step (100x), the
// node-steps per second of `bullet`, `bullet_native` and `mujoco`, a step in contact against one
// without (1.1x at n = 301), and two threads against one (1.6x).
std::vector<std::string> bench_summary(const std::vector<BenchRow>& rows);

}  // namespace tramp
