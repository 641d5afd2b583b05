// Engine `exact` for static metrics: the equilibrium equations R(x) = 0 (the sum of spring,
// gravity and penalty forces on every free node and on the ball) solved directly by Newton's
// method with an Eigen sparse factorisation of the tangent stiffness, and a backtracking line
// search on |R|. Dashpots carry no force at rest and do not enter.
#pragma once

#include "core/scene.hpp"
#include "core/state.hpp"

#include <string>

namespace tramp {

struct EquilibriumResult {
    bool converged = false;
    int iterations = 0;
    double residual = 0;  // largest force component left on any unknown (N)
    State state;  // positions at the solution (velocities zero)
    std::string failure;  // why it did not converge
};

struct EquilibriumOptions {
    double residual_tolerance = 1e-10;  // N, docs/metrics.md
    int max_iterations = 200;
};

// Starts from the scene's initial state (flat net, ball at its start position).
EquilibriumResult solve_equilibrium(const Scene& scene, const EquilibriumOptions& options = {});

}  // namespace tramp
