#include "model/row_contacts.hpp"

#include "model/force_laws.hpp"

#include <algorithm>
#include <cmath>

namespace tramp {

RowContacts::RowContacts(const Scene& scene, int trampoline, const Vec3& ball)
    : net_(scene.trampolines[trampoline]),
      frame_(net_),
      trampoline_(trampoline),
      radius_(scene.ball->radius),
      contact_stiffness_(scene.ball->contact_stiffness),
      ball_(ball),
      local_(net_.to_local(ball)),
      // The range only has to hold every node that can pass the exact test below, so it is
      // widened by far more than the round-off of the frame change and the bounds (1e-7 of the
      // scene's size, against ~1e-15).
      slack_(radius_ + 1e-7 * (net_.half_width() + radius_ + local_.cwiseAbs().maxCoeff())) {}

void RowContacts::find(int iy, const State& state, int row, const DriftBounds& row_bounds,
                       std::vector<ContactPush>& out, ContactTally& tally) const {
    const Vec3& local = local_;
    const double slack = slack_;
    const Vec3& ball = ball_;
    const double gap = std::max({0.0, local.z() - row_bounds.normal_max, row_bounds.normal_min - local.z()});
    if (gap > slack) return;
    if (!row_bounds.has_in_plane) {
        DriftBounds full;
        fold_row_drift(frame_, iy, state, row, full, true);
        find(iy, state, row, full, out, tally);
        return;
    }
    // A node within the ball is within `reach` of its centre in the plane, beyond its own drift.
    const double reach = std::sqrt(std::max(0.0, slack * slack - gap * gap)) + (slack - radius_);
    if (std::abs(net_.local_v(iy) - local.y()) > reach + row_bounds.in_plane_v) return;
    const double low = local.x() - reach - row_bounds.in_plane_u, high = local.x() + reach + row_bounds.in_plane_u;
    const double h = net_.half_width();
    if (high < -h || low > h) return;
    const int begin = std::max(0, static_cast<int>(std::ceil((low + h) / net_.spacing)));
    const int end = std::min(net_.n, static_cast<int>(std::floor((high + h) / net_.spacing)) + 1);
    // ContactTerm::visit's test and push, expression for expression.
    const double r2 = (radius_ + 0.0) * (radius_ + 0.0);
    for (int ix = begin; ix < end; ++ix) {
        const int i = row + ix;
        const Vec3 d = state.position.at(i) - ball;
        const double distance2 = d.squaredNorm();
        if (distance2 > r2) continue;
        if (tally.first_trampoline < 0) tally.first_trampoline = trampoline_;
        ++tally.contact_nodes;
        const double distance = std::sqrt(distance2);
        if (distance == 0.0) continue;  // a node at the centre has no push direction
        out.push_back({i, penalty_push(d, distance, radius_, contact_stiffness_)});
    }
}

}  // namespace tramp
