// Engine `exact` for static metrics: the equilibrium of the spring, gravity and penalty forces on
// every free node and on the ball, found as a stable minimum of the potential energy
// (exact/minimiser.hpp, docs/engines.md#exact). Dashpots carry no force at rest and do not enter.
#pragma once

#include "core/scene.hpp"
#include "core/state.hpp"

#include <string>

namespace tramp {

struct EquilibriumResult {
    bool converged = false;
    int iterations = 0;
    double residual = 0;  // largest force component left on any unknown (N)
    double tolerance = 0;  // the residual test's bound: relative_tolerance × the force scale (N)
    State state;  // positions at the solution (velocities zero)
    std::string failure;  // why it did not converge
};

struct EquilibriumOptions {
    // Of the scene's force scale, the largest of a node's weight, the ball's weight and a link's
    // force in the flat net (docs/engines.md#exact).
    double relative_tolerance = 1e-11;
    int max_iterations = 500;  // per solve
};

// Starts from the scene's initial state (flat net, ball at its start position); with a rest length
// > 0, from the equilibrium of the same scene with rest length 0 first.
EquilibriumResult solve_equilibrium(const Scene& scene, const EquilibriumOptions& options = {});

}  // namespace tramp
