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
#include <cmath>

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

// Kinetic damping settles a net in a few periods of its slowest mode, whose period grows as
// n·√(m/k): measured on seed_loaded with bullet at n = 41 and 81, 59·n steps a stage at dt = 1e-3
// (√(m/k)/dt = 14.1), 4.2 such lengths; 5 with the margin.
inline constexpr double kSlowestModeLengths = 5;

// The simulated time (s) a relaxation of `problem` takes to settle: kSlowestModeLengths times the
// largest n·√(m/k) among its nets. It is physics, the same for every scheme and dt: hard_fine's
// rest and loaded relaxations settle at t = 0.284 and 0.322 s under symplectic_euler, 0.308 and
// 0.327 s under adaptive, against its estimate of 0.43 s.
inline double relaxation_settling_seconds(const Scene& problem) {
    double longest = 0;
    for (const TrampolineSpec& t : problem.trampolines)
        longest = std::max(longest, t.n * std::sqrt(t.node_mass / t.stiffness));
    return kSlowestModeLengths * longest;
}

// The steps (samples of `dt`, for every scheme: each step of a relaxation advances the state by dt,
// an error-controlled scheme's included) a relaxation of `problem` may take over every attempt of
// its ladder: it stops at 1e-9 m/s (docs/metrics.md). A budget keeps a case that never settles
// finite: 5e8 node-steps (a few seconds of the model's CPU, a minute of Bullet's), but never less
// than twice the settling time at dt, so a fine net at a small dt is not cut off before its slowest
// mode has settled (hard_fine: 5e8 node-steps are 0.25 s of its 0.3 s), and at most 2e6 steps.
inline long relaxation_budget(const Scene& problem, double dt) {
    const double settling_steps = std::ceil(2 * relaxation_settling_seconds(problem) / dt);
    return static_cast<long>(std::min(2e6, std::max(std::floor(5e8 / problem.total_nodes()), settling_steps)));
}

}  // namespace tramp
