#include "core/observables.hpp"

#include <algorithm>
#include <cmath>

namespace tramp {

ContactCount count_contacts(const Scene& scene, const State& state) {
    ContactCount count;
    if (!scene.ball) return count;
    const double r2 = scene.ball->radius * scene.ball->radius;
    const Vec3& c = state.ball_position;
    int offset = 0;
    for (int t = 0; t < static_cast<int>(scene.trampolines.size()); ++t) {
        const int nodes = scene.trampolines[t].node_count();
        for (int i = offset; i < offset + nodes; ++i) {
            if ((state.position.at(i) - c).squaredNorm() <= r2) {
                if (count.first_trampoline < 0) count.first_trampoline = t;
                ++count.nodes;
            }
        }
        offset += nodes;
    }
    return count;
}

bool ball_behind_net(const Scene& scene, const State& state) {
    if (!scene.ball) return false;
    for (int t = 0; t < static_cast<int>(scene.trampolines.size()); ++t) {
        const TrampolineSpec& spec = scene.trampolines[t];
        const Vec3 ball = spec.to_local(state.ball_position);
        const double h = spec.half_width();
        if (std::abs(ball.x()) > h || std::abs(ball.y()) > h) continue;
        const int ix = std::clamp(static_cast<int>(std::floor((ball.x() + h) / spec.spacing)), 0, spec.n - 2);
        const int iy = std::clamp(static_cast<int>(std::floor((ball.y() + h) / spec.spacing)), 0, spec.n - 2);
        const int corner = scene.node_offset(t) + ix + spec.n * iy;
        double lowest = INFINITY;
        for (int node : {corner, corner + 1, corner + spec.n, corner + spec.n + 1})
            lowest = std::min(lowest, spec.to_local(state.position.at(node)).z());
        if (ball.z() < lowest) return true;
    }
    return false;
}

Energy energy(const Scene& scene, const State& state) {
    Energy e;
    const double g = scene.gravity;
    int offset = 0;
    for (const auto& t : scene.trampolines) {
        const int n = t.n;
        for (int iy = 0; iy < n; ++iy) {
            for (int ix = 0; ix < n; ++ix) {
                const int i = offset + ix + n * iy;
                const Vec3 x = state.position.at(i);
                if (!t.is_boundary(ix, iy)) {
                    e.kinetic += 0.5 * t.node_mass * state.velocity.at(i).squaredNorm();
                    e.gravitational += t.node_mass * g * x.z();
                }
                auto link = [&](int j) {
                    const double stretch = (state.position.at(j) - x).norm() - t.rest_length;
                    e.spring += 0.5 * t.stiffness * stretch * stretch;
                };
                if (ix < n - 1) link(i + 1);
                if (iy < n - 1) link(i + n);
            }
        }
        offset += t.node_count();
    }
    if (scene.ball) {
        const auto& b = *scene.ball;
        e.kinetic += 0.5 * b.mass * state.ball_velocity.squaredNorm();
        e.gravitational += b.mass * g * state.ball_position.z();
        for (int i = 0; i < state.position.size(); ++i) {
            const double d = (state.position.at(i) - state.ball_position).norm();
            if (d <= b.radius) e.penalty += 0.5 * b.contact_stiffness * (b.radius - d) * (b.radius - d);
        }
    }
    return e;
}

Eigen::ArrayXd normal_displacement(const Scene& scene, const State& state, int trampoline) {
    const auto& t = scene.trampolines[trampoline];
    const int offset = scene.node_offset(trampoline);
    const Vec3 normal = t.normal();
    Eigen::ArrayXd w(t.node_count());
    for (int iy = 0; iy < t.n; ++iy)
        for (int ix = 0; ix < t.n; ++ix) {
            const int id = ix + t.n * iy;
            w[id] = (state.position.at(offset + id) - t.flat_position(ix, iy)).dot(normal);
        }
    return w;
}

}  // namespace tramp
