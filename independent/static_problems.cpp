#include "independent/static_problems.hpp"

#include <cmath>

namespace tramp::independent {

// Gravity is uniform and the static metrics are differences from the flat net and its centre, so
// the problem is solved with the plate centre at the origin: a net 1 km away rests as one at the
// origin, its positions (and their round-off, ε·|X|, times the link stiffness in the residual)
// those of the net alone.
Scene rest_equilibrium_scene(const Scene& scene) {
    Scene rest;
    rest.trampolines = {scene.trampolines.front()};
    rest.trampolines.front().translation = Vec3::Zero();
    rest.gravity = scene.gravity;
    return rest;
}

std::optional<Scene> loaded_equilibrium_scene(const Scene& scene, std::string& why) {
    if (!scene.ball) {
        why = "the case has no ball";
        return std::nullopt;
    }
    const TrampolineSpec& net = scene.trampolines.front();
    if (std::abs(std::sin(net.theta_x)) > 1e-12 || std::cos(net.theta_x) < 0) {
        why = "trampoline 0 is not flat, a frictionless ball does not rest on it";
        return std::nullopt;
    }
    const double a = net.spacing, radius = scene.ball->radius;
    // The four corners of a cell lie a/√2 from its centre: a ball no wider passes between them.
    const double height_squared = radius * radius - a * a / 2;
    if (height_squared <= 0) {
        why = "the ball fits through a cell";
        return std::nullopt;
    }
    const double offset = net.n % 2 == 0 ? 0.0 : a / 2;
    const double c = std::cos(net.theta_x), s = std::sin(net.theta_x);
    const double w = std::sqrt(height_squared);
    // Rx(θ)·(u, v, w), written out: θ is 0 or within 1e-12 of it here.
    const Vec3 local_to_world(offset, offset * c - w * s, offset * s + w * c);
    Scene loaded = rest_equilibrium_scene(scene);
    BallSpec ball = *scene.ball;
    ball.position = local_to_world;  // the plate centre at the origin, as rest_equilibrium_scene
    ball.velocity = Vec3::Zero();
    ball.release_time = 0;
    loaded.ball = ball;
    return loaded;
}

}  // namespace tramp::independent
