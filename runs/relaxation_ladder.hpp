// Relaxation that settles wherever the dynamics are stable (docs/metrics.md, relaxation): the
// equilibrium of every scheme here does not depend on dt, so a relaxation that stalls at the
// case's dt (RelaxationResult::stalled, a contact cycle near the step's limit) starts again from
// the released state at half the dt, with a fresh engine of the same kind, until it settles. A
// scene that settles at the case's dt is relaxed exactly as before, to the same bits.
#pragma once

#include "core/engine.hpp"
#include "runs/relaxation.hpp"

#include <functional>
#include <memory>

namespace tramp {

// Halvings of dt tried after a stall: dt/32 at the end. Every failing variation of seed_loaded
// the issue lists settles at dt/2, and each halving doubles the steps a scene needs.
inline constexpr int kMaxRelaxationHalvings = 5;

struct LadderRelaxation {
    RelaxationResult result;  // of the last attempt
    double dt = 0;  // s, of the last attempt
    long steps = 0;  // over every attempt
    bool budget_spent = false;  // stopped: the attempts used every step of `budget`
};

// `build(dt)` makes the engine of the problem at that dt (it may throw); `budget` bounds the steps
// of all attempts together. `engine` holds the last attempt's engine at its final state, also when
// an attempt threw (its time says when). `heartbeat`, when given, hears each attempt's steps.
LadderRelaxation relax_halving_dt(const std::function<std::unique_ptr<Engine>(double)>& build, double dt, long budget,
                                  std::unique_ptr<Engine>& engine, StageHeartbeat* heartbeat = nullptr);

}  // namespace tramp
