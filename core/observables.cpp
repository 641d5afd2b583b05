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
        // TrampolineSpec::to_local's arithmetic with its sine and cosine taken once, not per point:
        // this runs after every step of a ball out of contact.
        // An untilted net (most) skips the two library calls: cos 0 = 1 and sin 0 = 0 exactly.
        const double cos_theta = spec.theta_x == 0 ? 1.0 : std::cos(spec.theta_x);
        const double sin_theta = spec.theta_x == 0 ? 0.0 : std::sin(spec.theta_x);
        auto to_local = [&](const Vec3& world) {
            const Vec3 d = world - spec.translation;
            return Vec3(d.x(), d.y() * cos_theta + d.z() * sin_theta, -d.y() * sin_theta + d.z() * cos_theta);
        };
        const Vec3 ball = to_local(state.ball_position);
        const double h = spec.half_width();
        if (spec.outside_footprint(ball)) continue;
        const int ix = std::clamp(static_cast<int>(std::floor((ball.x() + h) / spec.spacing)), 0, spec.n - 2);
        const int iy = std::clamp(static_cast<int>(std::floor((ball.y() + h) / spec.spacing)), 0, spec.n - 2);
        const int corner = scene.node_offset(t) + ix + spec.n * iy;
        double lowest = INFINITY;
        for (int node : {corner, corner + 1, corner + spec.n, corner + spec.n + 1})
            lowest = std::min(lowest, to_local(state.position.at(node)).z());
        if (ball.z() < lowest) return true;
    }
    return false;
}

Energy energy(const Scene& scene, const State& state, int nodes_in_contact) {
    // Plain loops over the node arrays: the energy is observed every step, and on a seed-sized net
    // these take half the time of the same sums as Eigen block expressions (141 ns against 285 ns
    // on the 7 × 7 net). Each sum runs in node order.
    Energy e;
    const double g = scene.gravity;
    const double *x = state.position.x.data(), *y = state.position.y.data(), *z = state.position.z.data();
    const double *u = state.velocity.x.data(), *v = state.velocity.y.data(), *w = state.velocity.z.data();
    int offset = 0;
    for (const auto& t : scene.trampolines) {
        const int n = t.n;
        double kinetic = 0, height = 0, springs = 0;
        // Free nodes are the interior (n − 2)² of the grid.
        for (int iy = 1; iy + 1 < n; ++iy)
            for (int i = offset + 1 + n * iy, end = i + n - 2; i < end; ++i) {
                kinetic += u[i] * u[i] + v[i] * v[i] + w[i] * w[i];
                height += z[i];
            }
        const double rest_length = t.rest_length;
        auto stretch2 = [&](int a, int b) {  // (L − L0)² of the link a → b (m²)
            const double dx = x[b] - x[a], dy = y[b] - y[a], dz = z[b] - z[a];
            const double length2 = dx * dx + dy * dy + dz * dz;
            if (rest_length == 0) return length2;  // no square root for a zero rest length
            const double stretch = std::sqrt(length2) - rest_length;
            return stretch * stretch;
        };
        // Links along ix (node to node + 1), then along iy (node to node + n).
        for (int iy = 0; iy < n; ++iy)
            for (int i = offset + n * iy, end = i + n - 1; i < end; ++i) springs += stretch2(i, i + 1);
        for (int i = offset, end = offset + n * (n - 1); i < end; ++i) springs += stretch2(i, i + n);
        e.kinetic += 0.5 * t.node_mass * kinetic;
        e.gravitational += t.node_mass * g * height;
        e.spring += 0.5 * t.stiffness * springs;
        offset += t.node_count();
    }
    if (scene.ball) {
        const auto& b = *scene.ball;
        const Vec3& c = state.ball_position;
        e.kinetic += 0.5 * b.mass * state.ball_velocity.squaredNorm();
        e.gravitational += b.mass * g * c.z();
        // The contact test of docs/physics.md, |X − C| ≤ R; a square root only for the nodes in it.
        const double r2 = b.radius * b.radius;
        double penalty = 0;
        for (int i = 0, end = nodes_in_contact == 0 ? 0 : offset; i < end; ++i) {
            const double dx = x[i] - c.x(), dy = y[i] - c.y(), dz = z[i] - c.z();
            const double distance2 = dx * dx + dy * dy + dz * dz;
            if (distance2 > r2) continue;
            const double depth = b.radius - std::sqrt(distance2);
            penalty += depth * depth;
        }
        e.penalty += 0.5 * b.contact_stiffness * penalty;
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

int probe_node(const Scene& scene) {
    constexpr int kProbeX = 1, kProbeY = 2, kSmallestNet = 6;
    if (scene.ball || scene.trampolines.empty() || scene.trampolines[0].n < kSmallestNet) return -1;
    return kProbeX + scene.trampolines[0].n * kProbeY;
}

double probe_displacement(const Scene& scene, const State& state) {
    const int node = probe_node(scene);
    if (node < 0) return NAN;
    const TrampolineSpec& t = scene.trampolines[0];
    return (state.position.at(node) - t.flat_position(node % t.n, node / t.n)).dot(t.normal());
}

}  // namespace tramp
