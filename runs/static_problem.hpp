// The static problems behind rest_sag, loaded_sag and ball_rest_z (docs/metrics.md): trampoline 0 alone
// (trampolines never touch each other), under its own weight, and with the ball resting in a cell.
#pragma once

#include "core/scene.hpp"
#include "core/state.hpp"

#include <optional>
#include <string>

namespace tramp {

// Trampoline 0 alone, no ball.
Scene rest_problem(const Scene& scene);

// Trampoline 0 alone with the ball released at rest over the equilibrium cell (centre cell for
// even n, the cell at (+spacing/2, +spacing/2) from the centre for odd n), touching its four
// corner nodes. Empty, with `why` set, when the case has no ball, trampoline 0 is not flat (a
// frictionless ball slides off a tilted one) or the ball fits through a cell.
std::optional<Scene> loaded_problem(const Scene& scene, std::string* why = nullptr);

struct StaticMeasures {
    double sag = 0;  // smallest node displacement along the plate normal (m, negative = down)
    double ball_height = 0;  // ball centre along the normal from the plate centre (m)
};

StaticMeasures measure_static(const Scene& problem, const State& equilibrium);

}  // namespace tramp
