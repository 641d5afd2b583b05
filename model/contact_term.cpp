#include "model/contact_term.hpp"

#include <algorithm>
#include <cmath>

namespace tramp {

ContactTerm::ContactTerm(const Scene& scene)
    : trampolines_(scene.trampolines), radius_(scene.ball->radius), contact_stiffness_(scene.ball->contact_stiffness) {
    for (std::size_t t = 0; t < trampolines_.size(); ++t) offsets_.push_back(scene.node_offset(static_cast<int>(t)));
}

namespace {

// How far the nodes of one trampoline are from their flat grid positions, in its frame (m).
struct DriftBounds {
    double in_plane_u = 0, in_plane_v = 0;   // largest |Δu|, |Δv|
    double normal_min = 0, normal_max = 0;   // range of w
};

DriftBounds drift_bounds(const TrampolineSpec& t, const State& s, int offset) {
    const double c = std::cos(t.theta_x), sn = std::sin(t.theta_x);
    const double tx = t.translation.x(), ty = t.translation.y(), tz = t.translation.z();
    double du_max = 0, dv_max = 0, w_min = 0, w_max = 0;
    for (int iy = 0; iy < t.n; ++iy) {
        const double v_rest = t.local_v(iy);
        const double* x = s.position.x.data() + offset + iy * t.n;
        const double* y = s.position.y.data() + offset + iy * t.n;
        const double* z = s.position.z.data() + offset + iy * t.n;
        for (int ix = 0; ix < t.n; ++ix) {
            const double dy = y[ix] - ty, dz = z[ix] - tz;
            const double du = std::abs(x[ix] - tx - t.local_u(ix));
            const double dv = std::abs(dy * c + dz * sn - v_rest);
            const double w = dz * c - dy * sn;
            du_max = std::max(du_max, du);
            dv_max = std::max(dv_max, dv);
            w_min = std::min(w_min, w);
            w_max = std::max(w_max, w);
        }
    }
    return {du_max, dv_max, w_min, w_max};
}

// Indices i in [0, n) with local coordinate −h + i·spacing within [low, high].
void index_range(double low, double high, const TrampolineSpec& t, int& begin, int& end) {
    const double h = t.half_width();
    begin = std::max(0, static_cast<int>(std::ceil((low + h) / t.spacing)));
    end = std::min(t.n, static_cast<int>(std::floor((high + h) / t.spacing)) + 1);
    if (high < -h || low > h) end = begin;  // also guards the int conversion far outside
}

}  // namespace

ContactWindow ContactTerm::window(const State& state, int trampoline, double margin) const {
    const TrampolineSpec& t = trampolines_[trampoline];
    const DriftBounds drift = drift_bounds(t, state, offsets_[trampoline]);
    const Vec3 ball = t.to_local(state.ball_position);
    // Widen by a round-off margin: the window only needs to be conservative, the test is exact.
    const double slack = radius_ + margin + 1e-9 * (t.half_width() + radius_ + ball.cwiseAbs().maxCoeff());
    ContactWindow w;
    if (ball.z() - slack > drift.normal_max || ball.z() + slack < drift.normal_min) return w;
    index_range(ball.x() - slack - drift.in_plane_u, ball.x() + slack + drift.in_plane_u, t, w.ix_begin, w.ix_end);
    index_range(ball.y() - slack - drift.in_plane_v, ball.y() + slack + drift.in_plane_v, t, w.iy_begin, w.iy_end);
    return w;
}

template <bool WithForces>
void ContactTerm::visit(const State& state, Forces& forces, double margin) const {
    const double r2 = (radius_ + margin) * (radius_ + margin);
    const Vec3 c = state.ball_position;
    for (int t = 0; t < static_cast<int>(trampolines_.size()); ++t) {
        const ContactWindow w = window(state, t, margin);
        if (w.empty()) continue;
        const int n = trampolines_[t].n;
        for (int iy = w.iy_begin; iy < w.iy_end; ++iy) {
            for (int ix = w.ix_begin; ix < w.ix_end; ++ix) {
                const int i = offsets_[t] + ix + n * iy;
                const Vec3 d = state.position.at(i) - c;
                const double distance2 = d.squaredNorm();
                if (distance2 > r2) continue;
                if (forces.first_trampoline < 0) forces.first_trampoline = t;
                ++forces.contact_nodes;
                if constexpr (WithForces) {
                    const double distance = std::sqrt(distance2);
                    if (distance == 0.0) continue;  // a node at the centre has no push direction
                    const Vec3 push = contact_stiffness_ * (radius_ - distance) / distance * d;
                    forces.node.x[i] += push.x();
                    forces.node.y[i] += push.y();
                    forces.node.z[i] += push.z();
                    forces.ball -= push;
                }
            }
        }
    }
}

void ContactTerm::accumulate(const State& state, Forces& forces) const { visit<true>(state, forces, 0.0); }
void ContactTerm::count(const State& state, Forces& forces) const { visit<false>(state, forces, 0.0); }

bool ContactTerm::within_reach(const State& state, double margin) const {
    Forces found;
    visit<false>(state, found, margin);
    return found.contact_nodes > 0;
}

}  // namespace tramp
