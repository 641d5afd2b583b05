#include "runs/static_problem.hpp"

#include "core/observables.hpp"

#include <cmath>

namespace tramp {

Scene rest_problem(const Scene& scene) {
    Scene problem;
    problem.trampolines = {scene.trampolines.at(0)};
    problem.gravity = scene.gravity;
    return problem;
}

std::optional<Scene> loaded_problem(const Scene& scene, std::string* why) {
    auto refuse = [&](const char* reason) -> std::optional<Scene> {
        if (why) *why = reason;
        return std::nullopt;
    };
    if (!scene.ball) return refuse("the case has no ball");
    const TrampolineSpec& t = scene.trampolines.at(0);
    if (std::abs(std::sin(t.theta_x)) > 1e-12 || std::cos(t.theta_x) < 0)
        return refuse("trampoline 0 is not flat, a frictionless ball does not rest on it");
    const double half_cell = t.spacing / 2.0;
    const double corner_distance2 = 2.0 * half_cell * half_cell;  // cell centre to a corner, squared
    const double radius = scene.ball->radius;
    if (t.fits_through_a_cell(radius)) return refuse("the ball fits through a cell");
    Scene problem = rest_problem(scene);
    BallSpec ball = *scene.ball;
    const double offset = (t.n % 2 == 0) ? 0.0 : half_cell;
    ball.position = t.to_world(offset, offset, std::sqrt(radius * radius - corner_distance2));
    ball.velocity.setZero();
    ball.release_time = 0;
    problem.ball = ball;
    return problem;
}

StaticMeasures measure_static(const Scene& problem, const State& equilibrium) {
    const TrampolineSpec& t = problem.trampolines.at(0);
    StaticMeasures m;
    m.sag = normal_displacement(problem, equilibrium, 0).minCoeff();
    if (problem.ball) m.ball_height = (equilibrium.ball_position - t.translation).dot(t.normal());
    return m;
}

}  // namespace tramp
