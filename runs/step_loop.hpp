// The one step-and-observe loop: an engine stepped `steps` times, observed once before the first
// step and after each (docs/metrics.md: every sample, t = 0 included). `tramp run` and `validate`
// (runs/runner), the derived tolerances (truth/derived_tolerance), `tramp sweep` (studies/sweep)
// and the stability map (studies/stability_map) all step through it, so a sample means the same
// state everywhere. The truth's runs step states by rk4 with located events, not an Engine: they
// observe through the same sample_of (truth/truth_run.cpp).
#pragma once

#include "core/engine.hpp"
#include "runs/loop_cost.hpp"

namespace tramp {

// `observe(k)` sees the engine after step k (k = 0: before any) and returns false to stop the
// run there. With a `cost`, each step's integration and (in `observe`) the rest of the loop body
// are timed as runs/loop_cost.hpp says; `cost->start()` and `stop()` are the caller's. Returns the
// steps taken.
template <typename Observe>
long step_and_observe(Engine& engine, long steps, Observe&& observe, LoopCost* cost = nullptr) {
    if (!observe(0L)) return 0;
    for (long k = 1; k <= steps; ++k) {
        if (cost) cost->begin_step(k);
        engine.step();
        if (cost) cost->end_part(LoopPart::integration);
        if (!observe(k)) return k;
    }
    return steps;
}

}  // namespace tramp
