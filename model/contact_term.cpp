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

// One row of nodes: |Δu|, |Δv| and w from their flat positions, folded into `bounds`. Written on
// four-wide GCC vector types: the compiler does not vectorise a max/min reduction on doubles by
// itself without -ffast-math (NaN and −0 rules), and this pass runs every step a ball exists.
using Lanes = double __attribute__((vector_size(32)));

inline Lanes lanes_abs(Lanes a) { return a < 0 ? -a : a; }
inline Lanes lanes_max(Lanes a, Lanes b) { return a > b ? a : b; }
inline Lanes lanes_min(Lanes a, Lanes b) { return a < b ? a : b; }

void fold_row(int count, const double* __restrict x, const double* __restrict y, const double* __restrict z,
              double u0, double spacing, double v_rest, double c, double s, double tx, double ty, double tz,
              DriftBounds& bounds) {
    constexpr int kWidth = 4;
    Lanes du_max = {}, dv_max = {}, w_min = {}, w_max = {};
    const Lanes step = {0, 1, 2, 3};
    int ix = 0;
    for (; ix + kWidth <= count; ix += kWidth) {
        Lanes xs, ys, zs;
        __builtin_memcpy(&xs, x + ix, sizeof xs);
        __builtin_memcpy(&ys, y + ix, sizeof ys);
        __builtin_memcpy(&zs, z + ix, sizeof zs);
        const Lanes dy = ys - ty, dz = zs - tz;
        const Lanes u_rest = u0 + (ix + step) * spacing;
        du_max = lanes_max(du_max, lanes_abs(xs - tx - u_rest));
        dv_max = lanes_max(dv_max, lanes_abs(dy * c + dz * s - v_rest));
        const Lanes w = dz * c - dy * s;
        w_min = lanes_min(w_min, w);
        w_max = lanes_max(w_max, w);
    }
    double u = bounds.in_plane_u, v = bounds.in_plane_v, lo = bounds.normal_min, hi = bounds.normal_max;
    for (int lane = 0; lane < kWidth; ++lane) {
        u = std::max(u, du_max[lane]);
        v = std::max(v, dv_max[lane]);
        lo = std::min(lo, w_min[lane]);
        hi = std::max(hi, w_max[lane]);
    }
    for (; ix < count; ++ix) {
        const double dy = y[ix] - ty, dz = z[ix] - tz;
        u = std::max(u, std::abs(x[ix] - tx - (u0 + ix * spacing)));
        v = std::max(v, std::abs(dy * c + dz * s - v_rest));
        lo = std::min(lo, dz * c - dy * s);
        hi = std::max(hi, dz * c - dy * s);
    }
    bounds = {u, v, lo, hi};
}

DriftBounds drift_bounds(const TrampolineSpec& t, const State& s, int offset) {
    const double c = std::cos(t.theta_x), sn = std::sin(t.theta_x);
    DriftBounds bounds;
    for (int iy = 0; iy < t.n; ++iy) {
        const int row = offset + iy * t.n;
        fold_row(t.n, s.position.x.data() + row, s.position.y.data() + row, s.position.z.data() + row, t.local_u(0),
                 t.spacing, t.local_v(iy), c, sn, t.translation.x(), t.translation.y(), t.translation.z(), bounds);
    }
    return bounds;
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
    // Every node lies in the slab normal_min ≤ w ≤ normal_max; a ball centre outside it by a gap g
    // reaches only √(r² − g²) in the plane (the contact disk of a ball pressed into a flat net,
    // far smaller than r), so the window shrinks to the nodes that can really be touched.
    const double gap = std::max({0.0, ball.z() - drift.normal_max, drift.normal_min - ball.z()});
    const double reach = std::sqrt(std::max(0.0, slack * slack - gap * gap)) + (slack - radius_);
    index_range(ball.x() - reach - drift.in_plane_u, ball.x() + reach + drift.in_plane_u, t, w.ix_begin, w.ix_end);
    index_range(ball.y() - reach - drift.in_plane_v, ball.y() + reach + drift.in_plane_v, t, w.iy_begin, w.iy_end);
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
