#include "core/ball_reach.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace tramp {

double distance_to_plate(const TrampolineSpec& t, const Vec3& point) {
    const Vec3 local = t.to_local(point);
    const double h = t.half_width();
    const double du = std::max(0.0, std::abs(local.x()) - h), dv = std::max(0.0, std::abs(local.y()) - h);
    return std::sqrt(du * du + dv * dv + local.z() * local.z());
}

double node_excursion_bound(const TrampolineSpec& t, double gravity) {
    if (!(t.stiffness > 0)) return INFINITY;
    const double pi = 3.14159265358979323846;
    const double free = static_cast<double>(t.n - 2) * (t.n - 2);
    const double links = static_cast<double>(t.link_count());
    const double sine = std::sin(pi / (2.0 * (t.n - 1)));
    const double lambda_min = 8.0 * t.stiffness * sine * sine;
    const double b = t.node_mass * std::abs(gravity) * std::sqrt(free);
    const double s = t.spacing, rest = t.rest_length;
    // a·|u|² − b·|u| − Q ≤ 0 with a = (1 − ε)·λmin/2: the largest root, for the best ε in (0, 1).
    auto bound_for = [&](double epsilon) {
        const double a = 0.5 * (1 - epsilon) * lambda_min;
        const double root = epsilon > 0 ? std::sqrt(epsilon) * s - rest / std::sqrt(epsilon) : 0.0;
        const double q = 0.5 * t.stiffness * links * root * root;
        return (b + std::sqrt(b * b + 4 * a * q)) / (2 * a);
    };
    double best = rest == 0 ? bound_for(0.0) : INFINITY;
    if (rest > 0) {
        if (rest < s) best = bound_for(rest / s);
        for (int i = 1; i < 400; ++i) best = std::min(best, bound_for(i / 400.0));
    }
    return 2.0 * best;
}

bool ball_can_reach_a_net(const Scene& scene, double duration) {
    if (!scene.ball) return false;
    if (!std::isfinite(duration)) return true;
    const BallSpec& ball = *scene.ball;
    std::vector<double> reach;
    for (const auto& t : scene.trampolines) reach.push_back(ball.radius + node_excursion_bound(t, scene.gravity));
    const double flight = std::max(0.0, duration - ball.release_time);
    // Speed is convex along a parabola: its largest value is at an end.
    const Vec3 end_velocity = ball.velocity - Vec3(0, 0, scene.gravity * flight);
    const double speed = std::max(ball.velocity.norm(), end_velocity.norm());
    constexpr int kSamples = 4096;
    const double step = flight / kSamples;
    const double margin = 0.5 * speed * step;
    for (int k = 0; k <= kSamples; ++k) {
        const double tau = k * step;
        const Vec3 p = ball.position + tau * ball.velocity - Vec3(0, 0, 0.5 * scene.gravity * tau * tau);
        for (std::size_t t = 0; t < scene.trampolines.size(); ++t)
            if (distance_to_plate(scene.trampolines[t], p) - margin <= reach[t]) return true;
        if (flight == 0) break;
    }
    return false;
}

}  // namespace tramp
