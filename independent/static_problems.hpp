// The two equilibrium problems of docs/metrics.md ("Static metrics"), built by the independent
// engine's own reading of that page from core/'s scene data (no function of core/ or runs/ is
// called): the rest problem is trampoline 0 alone under gravity, no ball; the loaded problem adds
// the case's ball at rest, released at once, touching the four corner nodes of one cell.
#pragma once

#include "core/scene.hpp"

#include <optional>
#include <string>

namespace tramp::independent {

// Trampoline 0 alone, its plate centre moved to the origin (the static metrics do not depend on
// where it is), the same gravity, no ball; it starts flat and at rest.
Scene rest_equilibrium_scene(const Scene& scene);

// The rest problem with the case's ball (mass, radius, contact stiffness) free from t = 0, at rest
// at local (u0, v0, √(R² − a²/2)) of trampoline 0 (centred at the origin): (0, 0) for even n (the plate centre is a cell
// centre), (a/2, a/2) for odd n (the plate centre is a node). Nothing, with `why`, when the scene
// has no ball, when trampoline 0 is not flat (|sin θ| > 1e-12 or cos θ < 0: a frictionless ball
// slides off a tilted net) or when the ball fits through a cell (R² ≤ a²/2).
std::optional<Scene> loaded_equilibrium_scene(const Scene& scene, std::string& why);

}  // namespace tramp::independent
