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
        const double cos_theta = std::cos(spec.theta_x), sin_theta = std::sin(spec.theta_x);
        auto to_local = [&](const Vec3& world) {
            const Vec3 d = world - spec.translation;
            return Vec3(d.x(), d.y() * cos_theta + d.z() * sin_theta, -d.y() * sin_theta + d.z() * cos_theta);
        };
        const Vec3 ball = to_local(state.ball_position);
        const double h = spec.half_width();
        if (std::abs(ball.x()) > h || std::abs(ball.y()) > h) continue;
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

// Whole-array passes (Eigen's explicit SIMD sums, which the compiler may not make of a scalar
// loop without reordering licence): the energy is observed after every step, and a node-by-node
// loop with a square root per link cost about twice the seed net's step.
Energy energy(const Scene& scene, const State& state) {
    using Grid = Eigen::Map<const Eigen::ArrayXXd>;  // (ix, iy) of one net: node ix + n·iy
    Energy e;
    const double g = scene.gravity;
    int offset = 0;
    for (const auto& t : scene.trampolines) {
        const int n = t.n;
        const Grid x(state.position.x.data() + offset, n, n), y(state.position.y.data() + offset, n, n),
            z(state.position.z.data() + offset, n, n);
        const Grid u(state.velocity.x.data() + offset, n, n), v(state.velocity.y.data() + offset, n, n),
            w(state.velocity.z.data() + offset, n, n);
        // Free nodes are the interior (n − 2)² of the grid.
        const int f = n - 2;
        e.kinetic += 0.5 * t.node_mass *
            (u.block(1, 1, f, f).square() + v.block(1, 1, f, f).square() + w.block(1, 1, f, f).square()).sum();
        e.gravitational += t.node_mass * g * z.block(1, 1, f, f).sum();
        // Links along ix (node to node + 1) and along iy (node to node + n).
        const double along_ix =
            (((x.bottomRows(n - 1) - x.topRows(n - 1)).square() + (y.bottomRows(n - 1) - y.topRows(n - 1)).square() +
              (z.bottomRows(n - 1) - z.topRows(n - 1)).square())
                 .sqrt() -
             t.rest_length)
                .square()
                .sum();
        const double along_iy =
            (((x.rightCols(n - 1) - x.leftCols(n - 1)).square() + (y.rightCols(n - 1) - y.leftCols(n - 1)).square() +
              (z.rightCols(n - 1) - z.leftCols(n - 1)).square())
                 .sqrt() -
             t.rest_length)
                .square()
                .sum();
        e.spring += 0.5 * t.stiffness * (along_ix + along_iy);
        offset += t.node_count();
    }
    if (scene.ball) {
        const auto& b = *scene.ball;
        const Vec3& c = state.ball_position;
        e.kinetic += 0.5 * b.mass * state.ball_velocity.squaredNorm();
        e.gravitational += b.mass * g * c.z();
        const auto distance = ((state.position.x - c.x()).square() + (state.position.y - c.y()).square() +
                               (state.position.z - c.z()).square())
                                  .sqrt();
        e.penalty +=
            0.5 * b.contact_stiffness * (distance <= b.radius).select((b.radius - distance).square(), 0.0).sum();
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
