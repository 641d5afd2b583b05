// The independent engine's equilibria by dynamic relaxation: its own equations of motion
// (independent/derivative.hpp) with a viscous damping −γ·v added on every free node and the ball,
// integrated by Boost.Odeint's error-controlled Dormand–Prince 5(4) until the largest residual
// force (the static force, velocities set to 0: dashpots carry none at rest) is below a stated
// fraction of the scene's force scale. The damping moves no equilibrium; it only removes energy.
// This shares nothing with `exact` (Newton's method on the energy) nor with the model's
// relaxation (kinetic damping, runs/relaxation.hpp).
#pragma once

#include "core/scene.hpp"
#include "independent/derivative.hpp"

#include <string>
#include <vector>

namespace tramp::independent {

// What a relaxation of one problem is planned to cost before it runs.
struct RelaxationPlan {
    double force_scale;  // N: the largest node weight, ball weight and flat-net link force
    double slowest_rate;  // rad/s: the estimate of the slowest mode's angular frequency
    double damping_rate;  // 1/s: γ
    double fastest_rate;  // rad/s: the estimate of the fastest rate a step must follow
    // N: the round-off floor of the residual test (plan_relaxation), below which no target is set
    double residual_floor;
    double simulated_seconds;  // s: the time allowed to settle
    long step_budget;  // tried steps allowed (accepted or rejected)
    int nodes;
};
RelaxationPlan plan_relaxation(const Scene& problem);

// The states at which the residual first fell below each of `residual_fractions` (decreasing
// fractions of the force scale), and the steps tried; `failure` says why the last was not reached
// (the budget ran out, or the state stopped being finite).
struct Relaxed {
    std::vector<StateVector> states;
    long steps = 0;
    double simulated_seconds = 0;
    std::string failure;
};
Relaxed relax(const Scene& problem, const std::vector<double>& residual_fractions);

// The largest residual force component (N) on a free node or the ball of `problem` at `y`.
double largest_residual(const Scene& problem, const StateVector& y);

}  // namespace tramp::independent
