// The contact pushes of one grid row, found while the row is still in cache: the second step of
// a two-step pass (row_sweep.hpp) needs the pushes of the state between its steps before that
// state exists as a whole, so it cannot use ContactTerm::pushes, whose window needs the drift
// bounds of every node. The row's own bounds rule the row out or bound its index range; inside
// that range every node gets ContactTerm's exact test and push, with the same expressions, so
// a net searched row by row gives the same list, in the same node order, as ContactTerm::pushes.
#pragma once

#include "model/contact_term.hpp"

#include <vector>

namespace tramp {

class RowContacts {
public:
    // For a ball centred at `ball` (m, world).
    RowContacts(const Scene& scene, int trampoline, const Vec3& ball);
    // Appends the pushes on row iy (its nodes start at `row_first_node`) to `out`, counting them
    // in `tally`. `row_bounds` bound this row alone at `state`; without their in-plane part the
    // row is folded again with it when the ball may reach it.
    void find(int iy, const State& state, int row_first_node, const DriftBounds& row_bounds,
              std::vector<ContactPush>& out, ContactTally& tally) const;
    const PlateFrame& frame() const { return frame_; }

private:
    TrampolineSpec net_;
    PlateFrame frame_;
    int trampoline_;
    double radius_;  // m
    double contact_stiffness_;  // N/m
    Vec3 ball_, local_;  // the ball's centre in the world and in the plate's frame (m)
    double slack_;  // radius_ widened for round-off (m)
};

}  // namespace tramp
