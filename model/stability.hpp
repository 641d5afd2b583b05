// Explicit stability estimate (docs/integrators.md): a Gershgorin bound on the eigenvalues of M⁻¹K at the flat
// start, with the link stiffness and, when the case has a ball, the penalty stiffness on a node.
// A free node row holds its four links twice (diagonal and neighbour blocks) and the contact twice
// (node and ball blocks): ω_max² ≤ (8·‖K_link‖ + 2·k_c)/node_mass, where ‖K_link‖ = k·max(1, |1 − L0/L|)
// is the largest eigenvalue of a link's tangent stiffness. The ball row with one contact gives
// 2·k_c/ball_mass. Dashpots are left out: along-link damping barely touches the stiff modes here.
#pragma once

#include "core/scene.hpp"

#include <string>

namespace tramp {

struct StabilityEstimate {
    double omega_max = 0;        // rad/s
    std::string stiffest;        // what sets it, for error messages
    double dt_limit(double integrator_limit) const { return omega_max > 0 ? integrator_limit / omega_max : 1e300; }
};

StabilityEstimate estimate_stability(const Scene& scene);

class Integrator;

// Throws std::invalid_argument when dt exceeds the integrator's limit for this scene; the message
// prints the estimate and a dt that would work.
void require_stable_dt(const Scene& scene, double dt, const Integrator& integrator);

// A round number at or below 0.9 of the limit.
double suggested_dt(double dt_limit);

}  // namespace tramp
