// Google Benchmark of the model's hot path: one force evaluation and one symplectic Euler step on
// a flat net of n×n nodes (spacing keeps the seed's 6 m square), with and without the ball held
// in contact. Run: build/release/tests/bench/force_kernel_benchmark
#include "model/forces.hpp"
#include "model/model_engine.hpp"

#include <benchmark/benchmark.h>

namespace tramp {
namespace {

Scene net(int n, bool ball_in_contact) {
    TrampolineSpec t;
    t.n = n;
    t.spacing = 6.0 / (n - 1);
    Scene s;
    s.trampolines = {t};
    if (ball_in_contact) {
        BallSpec b;
        b.position = Vec3(0.013, 0.007, b.radius - 0.05);
        b.release_time = 1e9;
        s.ball = b;
    }
    return s;
}

void ForceEvaluation(benchmark::State& bench) {
    const Scene s = net(static_cast<int>(bench.range(0)), bench.range(1) != 0);
    const ForceModel model(s);
    State state = initial_state(s);
    Forces forces;
    model.evaluate(state, forces);
    for (auto _ : bench) {
        model.evaluate(state, forces);
        benchmark::DoNotOptimize(forces.node.z.data());
    }
    bench.counters["node_evaluations/s"] = benchmark::Counter(double(s.total_nodes()), benchmark::Counter::kIsIterationInvariantRate);
}

void SymplecticEulerStep(benchmark::State& bench) {
    const Scene s = net(static_cast<int>(bench.range(0)), bench.range(1) != 0);
    RunSettings run;
    run.dt = 1e-4;
    ModelEngine engine(s, run);
    for (auto _ : bench) engine.step();
    bench.counters["node_steps/s"] = benchmark::Counter(double(s.total_nodes()), benchmark::Counter::kIsIterationInvariantRate);
}

BENCHMARK(ForceEvaluation)->ArgsProduct({{7, 31, 101, 301}, {0, 1}});
BENCHMARK(SymplecticEulerStep)->ArgsProduct({{7, 31, 101, 301}, {0, 1}});

}  // namespace
}  // namespace tramp

BENCHMARK_MAIN();
