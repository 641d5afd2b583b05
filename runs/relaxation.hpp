// Static equilibrium found by a dynamic engine (docs/metrics.md): the net's own dashpots act along almost
// horizontal links and hardly damp vertical motion, so relaxation adds kinetic damping — every
// velocity is zeroed whenever the total kinetic energy stops rising (the state passed an energy
// minimum along its path) — which changes no equilibrium. Converged when, after an ordinary step,
// the largest node and ball speed is below the tolerance. Stops early when the engine diverges:
// an unstable Bullet or MuJoCo step would otherwise run the whole budget (2e6 steps, minutes).
#pragma once

#include "core/engine.hpp"
#include "runs/stage_heartbeat.hpp"

#include <algorithm>

namespace tramp {

struct RelaxationResult {
    bool converged = false;
    long steps = 0;
    double max_speed = 0;  // m/s, after the last step
    bool ball_left_the_net = false;  // stopped: the ball was out of contact for 1 s
    // stopped: a speed went non-finite or the energy ran away (energy_ran_away), checked every
    // 256 steps: the step is unstable. Kinetic damping only removes energy, so a stable engine's
    // total never rises far above its start.
    bool diverged = false;
    // stopped: the kinetic-energy peaks (the energy each reset removes) stopped falling. With a
    // dt near the contact's limit, the symplectic schemes' penalty contact gains a little energy
    // at each touch and a ball chattering on the net feeds a cycle that the resets balance
    // (seed_loaded at stiffness 505 N/m: speed 0.02 m/s for 2e6 steps); a smaller dt has none.
    bool stalled = false;
};

// Stalled: since the highest kinetic-energy peak, the lowest peak has not halved for this many
// resets, nor for as many resets as it took to reach it. A settling net halves its peaks every few
// resets (the seed net every 2 to 4), so only a cycle, resetting every step or two, waits that
// long; a single slow swing (one reset in thousands of steps) is no stall.
inline constexpr long kStallResets = 500;

// The speed below which a relaxation has settled (m/s, docs/metrics.md).
inline constexpr double kSettledSpeed = 1e-9;

// `heartbeat`, when given, hears every step (a stage over 10 s says so).
RelaxationResult relax(Engine& engine, long max_steps, double speed_tolerance = kSettledSpeed,
                       StageHeartbeat* heartbeat = nullptr);

// The steps a relaxation of `problem` may take, over every attempt of its ladder: it stops at 1e-9
// m/s (docs/metrics.md), and a budget of node-steps keeps a case that never settles (or a very
// fine net, whose slowest mode takes long to damp) finite: at most 2e6 steps, and 5e8 node-steps
// (a few seconds of the model's CPU, a minute of Bullet's).
inline long relaxation_budget(const Scene& problem) {
    return std::min<long>(2'000'000, static_cast<long>(5e8 / problem.total_nodes()));
}

}  // namespace tramp
