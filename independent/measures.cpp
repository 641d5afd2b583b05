#include "independent/measures.hpp"

#include <algorithm>
#include <cmath>

namespace tramp::independent {

Eigen::Vector3d point(const StateVector& y, int offset) { return {y[offset], y[offset + 1], y[offset + 2]}; }

namespace {

Eigen::Vector3d centre_of(const NetLayout& layout, const StateVector& y) {
    return point(y, StateLayout{layout.nodes}.ball_offset());
}

double links_energy(const NetLayout& layout, const StateVector& y) {
    double spring = 0;
    for (const Link& l : layout.links) {
        const double stretch = (point(y, 3 * l.j) - point(y, 3 * l.i)).norm() - l.rest_length;
        spring += 0.5 * l.stiffness * stretch * stretch;
    }
    return spring;
}

// The lowest local w of the four corner nodes of the cell of net `t` over local (u, v).
double cell_floor(const NetLayout& layout, int t, const StateVector& y, double u, double v) {
    const NetFrame& f = layout.frames[t];
    auto cell = [&](double s) {
        return std::clamp(static_cast<int>(std::floor((s + f.half_width) / f.spacing)), 0, f.n - 2);
    };
    const int cx = cell(u), cy = cell(v);
    double lowest = INFINITY;
    for (int dy = 0; dy < 2; ++dy)
        for (int dx = 0; dx < 2; ++dx) {
            const int id = f.first_node + (cx + dx) + f.n * (cy + dy);
            lowest = std::min(lowest, layout.to_local(t, point(y, 3 * id)).z());
        }
    return lowest;
}

}  // namespace

double gap(const NetLayout& layout, const Ball& ball, const StateVector& y, int i) {
    return (point(y, 3 * i) - centre_of(layout, y)).norm() - ball.radius;
}

Touching touching(const NetLayout& layout, const Ball& ball, const StateVector& y) {
    Touching t;
    t.in_contact.assign(layout.nodes, 0);
    for (int i = 0; i < layout.nodes; ++i) {
        if (gap(layout, ball, y, i) > 0) continue;
        t.in_contact[i] = 1;
        ++t.count;
        if (t.first_trampoline < 0 || layout.net_of[i] < t.first_trampoline) t.first_trampoline = layout.net_of[i];
    }
    return t;
}

double energy(const NetLayout& layout, const std::optional<Ball>& ball, double gravity, const StateVector& y) {
    const StateLayout at{layout.nodes};
    double e = links_energy(layout, y);
    for (int i = 0; i < layout.nodes; ++i) {
        if (layout.inverse_mass[i] == 0) continue;  // fixed nodes neither move nor fall
        const Eigen::Vector3d u = point(y, at.velocity_offset() + 3 * i);
        e += 0.5 * layout.mass[i] * u.squaredNorm() + layout.mass[i] * gravity * y[3 * i + 2];
    }
    if (!ball) return e;
    const Eigen::Vector3d v = point(y, at.ball_velocity_offset());
    e += 0.5 * ball->mass * v.squaredNorm() + ball->mass * gravity * y[at.ball_offset() + 2];
    for (int i = 0; i < layout.nodes; ++i) {
        const double depth = -gap(layout, *ball, y, i);
        if (depth >= 0) e += 0.5 * ball->contact_stiffness * depth * depth;
    }
    return e;
}

bool behind_a_net(const NetLayout& layout, const StateVector& y) {
    const Eigen::Vector3d centre = centre_of(layout, y);
    for (int t = 0; t < static_cast<int>(layout.frames.size()); ++t) {
        const Eigen::Vector3d local = layout.to_local(t, centre);
        const double h = layout.frames[t].half_width;
        if (std::abs(local.x()) > h || std::abs(local.y()) > h) continue;
        if (local.z() < cell_floor(layout, t, y, local.x(), local.y())) return true;
    }
    return false;
}

int free_net_probe(const NetLayout& layout, bool has_ball) {
    // On a smaller net every free node lies on one of the square's axes of symmetry.
    constexpr int kSmallestProbedNet = 6;
    if (has_ball || layout.frames.empty() || layout.frames[0].n < kSmallestProbedNet) return -1;
    const NetFrame& net = layout.frames[0];
    return net.first_node + 1 + net.n * 2;
}

double probe_w(const NetLayout& layout, int probe, const StateVector& y) {
    return layout.to_local(0, point(y, 3 * probe)).z();
}

}  // namespace tramp::independent
