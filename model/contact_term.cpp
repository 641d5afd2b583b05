#include "model/contact_term.hpp"

#include "model/force_laws.hpp"

#include <algorithm>
#include <cmath>

namespace tramp {

ContactTerm::ContactTerm(const Scene& scene)
    : trampolines_(scene.trampolines), radius_(scene.ball->radius), contact_stiffness_(scene.ball->contact_stiffness) {
    for (std::size_t t = 0; t < trampolines_.size(); ++t) {
        offsets_.push_back(scene.node_offset(static_cast<int>(t)));
        frames_.emplace_back(trampolines_[t]);
    }
}

namespace {

// Indices i in [0, n) with local coordinate −h + i·spacing within [low, high].
void index_range(double low, double high, const TrampolineSpec& t, int& begin, int& end) {
    const double h = t.half_width();
    begin = std::max(0, static_cast<int>(std::ceil((low + h) / t.spacing)));
    end = std::min(t.n, static_cast<int>(std::floor((high + h) / t.spacing)) + 1);
    if (high < -h || low > h) end = begin;  // also guards the int conversion far outside
}

}  // namespace

ContactWindow ContactTerm::window(const State& state, int trampoline, double margin) const {
    return window(state, trampoline, drift_bounds_of(state, trampoline), margin);
}

double ContactTerm::search_radius(const TrampolineSpec& t, const Vec3& ball_local, double margin) const {
    // Widened by a round-off margin: the window only needs to be conservative, the test is exact.
    return radius_ + margin + 1e-9 * (t.half_width() + radius_ + ball_local.cwiseAbs().maxCoeff());
}

bool ContactTerm::reaches_slab(const State& state, int trampoline, const DriftBounds& drift, double margin) const {
    const TrampolineSpec& t = trampolines_[trampoline];
    const Vec3 ball = t.to_local(state.ball_position);
    const double slack = search_radius(t, ball, margin);
    return ball.z() - slack <= drift.normal_max && ball.z() + slack >= drift.normal_min;
}

ContactWindow ContactTerm::window(const State& state, int trampoline, const DriftBounds& drift, double margin) const {
    const TrampolineSpec& t = trampolines_[trampoline];
    const Vec3 ball = t.to_local(state.ball_position);
    const double slack = search_radius(t, ball, margin);
    ContactWindow w;
    if (ball.z() - slack > drift.normal_max || ball.z() + slack < drift.normal_min) return w;
    // Bounds without their in-plane part rule out only a ball clear of the slab.
    if (!drift.has_in_plane) return window(state, trampoline, margin);
    // Every node lies in the slab normal_min ≤ w ≤ normal_max; a ball centre outside it by a gap g
    // reaches only √(r² − g²) in the plane (the contact disk of a ball pressed into a flat net,
    // far smaller than r), so the window shrinks to the nodes that can really be touched.
    const double gap = std::max({0.0, ball.z() - drift.normal_max, drift.normal_min - ball.z()});
    const double reach = std::sqrt(std::max(0.0, slack * slack - gap * gap)) + (slack - radius_);
    index_range(ball.x() - reach - drift.in_plane_u, ball.x() + reach + drift.in_plane_u, t, w.ix_begin, w.ix_end);
    index_range(ball.y() - reach - drift.in_plane_v, ball.y() + reach + drift.in_plane_v, t, w.iy_begin, w.iy_end);
    return w;
}

template <bool WithForces, class PushSink>
void ContactTerm::visit(const State& state, const DriftBounds* known_bounds, double margin, ContactTally& tally,
                        PushSink&& apply_push) const {
    const double r2 = (radius_ + margin) * (radius_ + margin);
    const Vec3 c = state.ball_position;
    for (int t = 0; t < static_cast<int>(trampolines_.size()); ++t) {
        const ContactWindow w = known_bounds ? window(state, t, known_bounds[t], margin) : window(state, t, margin);
        if (w.empty()) continue;
        const int n = trampolines_[t].n;
        for (int iy = w.iy_begin; iy < w.iy_end; ++iy) {
            for (int ix = w.ix_begin; ix < w.ix_end; ++ix) {
                const int i = offsets_[t] + ix + n * iy;
                const Vec3 d = state.position.at(i) - c;
                const double distance2 = d.squaredNorm();
                if (distance2 > r2) continue;
                if (tally.first_trampoline < 0) tally.first_trampoline = t;
                ++tally.contact_nodes;
                if constexpr (WithForces) {
                    const double distance = std::sqrt(distance2);
                    if (distance == 0.0) continue;  // a node at the centre has no push direction
                    apply_push(i, penalty_push(d, distance, radius_, contact_stiffness_));
                } else {
                    apply_push(i, Vec3::Zero());  // without forces the sink only hears which node
                }
            }
        }
    }
}

void ContactTerm::accumulate(const State& state, Forces& forces) const {
    ContactTally tally{forces.contact_nodes, forces.first_trampoline};
    visit<true>(state, nullptr, 0.0, tally, [&](int i, const Vec3& push) {
        forces.node.x[i] += push.x();
        forces.node.y[i] += push.y();
        forces.node.z[i] += push.z();
        forces.ball -= push;
    });
    forces.contact_nodes = tally.contact_nodes;
    forces.first_trampoline = tally.first_trampoline;
}

void ContactTerm::pushes(const State& state, const DriftBounds* bounds, ContactPushes& out) const {
    out.clear();
    visit<true>(state, bounds, 0.0, out.tally, [&](int i, const Vec3& push) { out.pushes.push_back({i, push}); });
}

void ContactTerm::count(const State& state, Forces& forces) const {
    // A count needs no window: finding one takes a pass over the net (its drift bounds) as long as
    // the test itself, so every node is tested directly, with the arithmetic of visit(): the same
    // count. This runs once per observed sample.
    const double r2 = radius_ * radius_;
    const Vec3 c = state.ball_position;
    const double* x = state.position.x.data();
    const double* y = state.position.y.data();
    const double* z = state.position.z.data();
    for (int t = 0; t < static_cast<int>(trampolines_.size()); ++t) {
        int found = 0;
        for (int i = offsets_[t], end = offsets_[t] + trampolines_[t].node_count(); i < end; ++i) {
            const double dx = x[i] - c.x(), dy = y[i] - c.y(), dz = z[i] - c.z();
            found += dx * dx + dy * dy + dz * dz <= r2;
        }
        if (found > 0 && forces.first_trampoline < 0) forces.first_trampoline = t;
        forces.contact_nodes += found;
    }
}

void ContactTerm::nodes_within(const State& state, double margin, std::vector<int>& out) const {
    out.clear();
    ContactTally tally;
    visit<false>(state, nullptr, margin, tally, [&](int i, const Vec3&) { out.push_back(i); });
}

bool ContactTerm::within_reach(const State& state, double margin) const {
    ContactTally tally;
    visit<false>(state, nullptr, margin, tally, [](int, const Vec3&) {});
    return tally.contact_nodes > 0;
}

}  // namespace tramp
