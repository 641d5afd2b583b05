// Static equilibrium found by a dynamic engine (docs/metrics.md): the net's own dashpots act along almost
// horizontal links and hardly damp vertical motion, so relaxation adds kinetic damping — every
// velocity is zeroed whenever the total kinetic energy stops rising (the state passed an energy
// minimum along its path) — which changes no equilibrium. Converged when, after an ordinary step,
// the largest node and ball speed is below the tolerance.
#pragma once

#include "core/engine.hpp"

namespace tramp {

struct RelaxationResult {
    bool converged = false;
    long steps = 0;
    double max_speed = 0;   // m/s, after the last step
    bool ball_left_the_net = false;   // stopped: the ball was out of contact for 1 s
    bool diverged = false;            // stopped: a speed went non-finite (the step is unstable)
};

RelaxationResult relax(Engine& engine, long max_steps, double speed_tolerance = 1e-9);

}  // namespace tramp
