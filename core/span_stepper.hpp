// One step of any length from any state, of an engine's own physics and scheme: what the converged
// truth (truth/truth_run.hpp) steps with, since it steps onto located events and bisects a step to
// find them, which Engine::step at a fixed dt cannot. An engine that offers it says so in its
// registration (core/engine_registration.hpp).
#pragma once

#include "core/state.hpp"

namespace tramp {

class SpanStepper {
public:
    virtual ~SpanStepper() = default;
    // Advances `state` by `span` seconds (its time left as it was: the caller sets it), the ball
    // moving only when `ball_free` (a held ball stays where it is).
    virtual void step(State& state, double span, bool ball_free) = 0;
};

}  // namespace tramp
