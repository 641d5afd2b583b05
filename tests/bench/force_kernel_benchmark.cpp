// Google Benchmark of the model's hot path: one force evaluation and one symplectic Euler step on
// tramp bench's scene (studies/bench.hpp); second argument: 0 no ball, 1 the ball held pressed 5 cm
// into the centre, 2 the ball held 5 m above the net (the contact search runs and finds nothing).
// Run: build/release/tests/bench/force_kernel_benchmark
#include "model/forces.hpp"
#include "model/integrators/symplectic_euler.hpp"
#include "model/model_engine.hpp"
#include "studies/bench.hpp"

#include <benchmark/benchmark.h>

namespace tramp {
namespace {

BenchBall ball_of(benchmark::State& bench) {
    switch (bench.range(1)) {
        case 0:
            return BenchBall::none;
        case 1:
            return BenchBall::in_contact;
        default:
            return BenchBall::above;
    }
}

void ForceEvaluation(benchmark::State& bench) {
    const Scene s = bench_scene(static_cast<int>(bench.range(0)), ball_of(bench));
    const ForceModel model(s);
    State state = initial_state(s);
    Forces forces;
    model.evaluate(state, forces);
    for (auto _ : bench) {
        model.evaluate(state, forces);
        benchmark::DoNotOptimize(forces.node.z.data());
    }
    bench.counters["node_evaluations/s"] =
        benchmark::Counter(double(s.total_nodes()), benchmark::Counter::kIsIterationInvariantRate);
}

void SymplecticEulerStep(benchmark::State& bench) {
    const Scene s = bench_scene(static_cast<int>(bench.range(0)), ball_of(bench));
    RunSettings run;
    run.dt = 1e-4;
    ModelEngine engine(s, run);
    for (auto _ : bench) engine.step();
    bench.counters["node_steps/s"] =
        benchmark::Counter(double(s.total_nodes()), benchmark::Counter::kIsIterationInvariantRate);
}

// The integrator alone (no engine around it), on `threads` threads (third argument), one step per
// pass or two (fourth: SymplecticEuler::advance, the temporal blocking of row_sweep.hpp).
void SymplecticEulerPasses(benchmark::State& bench) {
    const Scene s = bench_scene(static_cast<int>(bench.range(0)), ball_of(bench));
    const ForceModel model(s, static_cast<int>(bench.range(2)));
    const bool two_per_pass = bench.range(3) == 2;
    State state = initial_state(s);
    SymplecticEuler scheme;
    for (auto _ : bench) {
        if (two_per_pass)
            scheme.advance(model, 0.0, state, 1e-4, 2);
        else
            for (int k = 0; k < 2; ++k) scheme.step(model, 0.0, state, 1e-4);
    }
    bench.counters["node_steps/s"] =
        benchmark::Counter(2.0 * s.total_nodes(), benchmark::Counter::kIsIterationInvariantRate);
}

BENCHMARK(ForceEvaluation)->ArgsProduct({{7, 31, 101, 301}, {0, 1, 2}});
BENCHMARK(SymplecticEulerStep)->ArgsProduct({{7, 31, 51, 71, 101, 301}, {0, 1, 2}});
BENCHMARK(SymplecticEulerPasses)->ArgsProduct({{101, 151, 201, 301, 1001}, {1, 2}, {1, 2}, {1, 2}})->UseRealTime();

}  // namespace
}  // namespace tramp

BENCHMARK_MAIN();
