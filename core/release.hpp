// When a held ball is let go (docs/physics.md): it is free for the step that starts at time t
// once t reaches release_time. Every dynamic engine asks this one rule.
#pragma once

namespace tramp {

// Step start times are k·dt with round-off; the 1e-9·dt slack keeps a release at an exact
// multiple of dt on that step and never moves it by a whole step.
constexpr bool ball_free_for_step(double step_start, double release_time, double dt) {
    return step_start >= release_time - 1e-9 * dt;
}

}  // namespace tramp
