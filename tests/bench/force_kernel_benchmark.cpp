// Google Benchmark of the model's hot path: one force evaluation and one symplectic Euler step on
// a flat net of n×n nodes (spacing keeps the seed's 6 m square); second argument: 0 no ball,
// 1 the ball held pressed 5 cm into the centre, 2 the ball held 5 m above the net (the contact
// search runs and finds nothing). Run: build/release/tests/bench/force_kernel_benchmark
#include "model/forces.hpp"
#include "model/model_engine.hpp"

#include <benchmark/benchmark.h>

namespace tramp {
namespace {

enum class Ball { none = 0, in_contact = 1, above = 2 };

Scene net(int n, Ball ball) {
    TrampolineSpec t;
    t.n = n;
    t.spacing = 6.0 / (n - 1);
    Scene s;
    s.trampolines = {t};
    if (ball != Ball::none) {
        BallSpec b;
        b.position = ball == Ball::in_contact ? Vec3(0.013, 0.007, b.radius - 0.05) : Vec3(0, 0, b.radius + 5);
        b.release_time = 1e9;
        s.ball = b;
    }
    return s;
}

void ForceEvaluation(benchmark::State& bench) {
    const Scene s = net(static_cast<int>(bench.range(0)), static_cast<Ball>(bench.range(1)));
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
    const Scene s = net(static_cast<int>(bench.range(0)), static_cast<Ball>(bench.range(1)));
    RunSettings run;
    run.dt = 1e-4;
    ModelEngine engine(s, run);
    for (auto _ : bench) engine.step();
    bench.counters["node_steps/s"] = benchmark::Counter(double(s.total_nodes()), benchmark::Counter::kIsIterationInvariantRate);
}

BENCHMARK(ForceEvaluation)->ArgsProduct({{7, 31, 101, 301}, {0, 1, 2}});
BENCHMARK(SymplecticEulerStep)->ArgsProduct({{7, 31, 51, 71, 101, 301}, {0, 1, 2}});

}  // namespace
}  // namespace tramp

BENCHMARK_MAIN();
