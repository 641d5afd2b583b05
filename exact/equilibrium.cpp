#include "exact/equilibrium.hpp"

#include "exact/minimiser.hpp"
#include "exact/potential.hpp"

#include <algorithm>

namespace tramp {

namespace {

// No unknown moves more than a quarter of the smallest spacing or of the ball's radius in one step:
// a step cannot carry the ball past a node it would touch, nor a node across a cell.
double largest_step(const Scene& scene) {
    double length = scene.ball ? scene.ball->radius : scene.trampolines.at(0).spacing;
    for (const auto& t : scene.trampolines) length = std::min(length, t.spacing);
    return 0.25 * length;
}

EquilibriumResult solve_from(const Scene& scene, const State& start, const EquilibriumOptions& options) {
    const Potential potential(scene, start);
    MinimiserOptions minimiser;
    minimiser.relative_tolerance = options.relative_tolerance;
    minimiser.max_iterations = options.max_iterations;
    minimiser.max_step = largest_step(scene);
    const MinimiserResult m = minimise(potential, minimiser);
    EquilibriumResult result;
    result.converged = m.converged;
    result.iterations = m.iterations;
    result.residual = m.residual;
    result.tolerance = m.tolerance;
    result.state = potential.state(m.displacement);
    result.failure = m.failure;
    return result;
}

}  // namespace

EquilibriumResult solve_equilibrium(const Scene& scene, const EquilibriumOptions& options) {
    validate_scene(scene);
    const bool any_rest_length = std::any_of(scene.trampolines.begin(), scene.trampolines.end(),
                                             [](const auto& t) { return t.rest_length > 0; });
    if (!any_rest_length) return solve_from(scene, initial_state(scene), options);
    // Start from the zero-rest-length net, which is linear and always hangs: from the flat state a
    // slack net may reach the inverted arch above it, which balances gravity too.
    Scene linear = scene;
    for (auto& t : linear.trampolines) t.rest_length = 0;
    const EquilibriumResult hanging = solve_from(linear, initial_state(linear), options);
    if (hanging.converged) {
        State start = initial_state(scene);
        start.position = hanging.state.position;
        start.ball_position = hanging.state.ball_position;
        EquilibriumResult warm = solve_from(scene, start, options);
        if (warm.converged) return warm;
    }
    return solve_from(scene, initial_state(scene), options);
}

}  // namespace tramp
