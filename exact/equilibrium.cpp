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

// The rest length as a fraction of the scene's, on every trampoline.
Scene with_rest_length_fraction(const Scene& scene, double fraction) {
    Scene s = scene;
    for (auto& t : s.trampolines) t.rest_length *= fraction;
    return s;
}

// The smallest step of the rest-length continuation, as a fraction of the rest length.
constexpr double kSmallestRestLengthStep = 1.0 / 64;

// A continuation in the rest length from the zero-rest-length net, which is linear and always
// hangs: each solve starts from the last equilibrium found, first the whole way, then in halved
// steps where a solve fails (a slack net that must sag far, the ball following it), doubling the
// step again after each success. From the flat state a slack net may reach the inverted arch
// above it instead, which balances gravity too.
EquilibriumResult continued_in_rest_length(const Scene& scene, const EquilibriumOptions& options) {
    EquilibriumResult last = solve_from(with_rest_length_fraction(scene, 0), initial_state(scene), options);
    if (!last.converged) return last;
    State reached = last.state;
    double done = 0, step = 1;
    while (done < 1) {
        const double fraction = std::min(1.0, done + step);
        const Scene s = with_rest_length_fraction(scene, fraction);
        State start = initial_state(s);
        start.position = reached.position;
        start.ball_position = reached.ball_position;
        last = solve_from(s, start, options);
        if (last.converged) {
            done = fraction, reached = last.state, step *= 2;
        } else if ((step /= 2) < kSmallestRestLengthStep) {
            return last;
        }
    }
    return last;
}

}  // namespace

EquilibriumResult solve_equilibrium(const Scene& scene, const EquilibriumOptions& options) {
    validate_scene(scene);
    const bool any_rest_length = std::any_of(scene.trampolines.begin(), scene.trampolines.end(),
                                             [](const auto& t) { return t.rest_length > 0; });
    if (!any_rest_length) return solve_from(scene, initial_state(scene), options);
    EquilibriumResult continued = continued_in_rest_length(scene, options);
    if (continued.converged) return continued;
    return solve_from(scene, initial_state(scene), options);
}

}  // namespace tramp
