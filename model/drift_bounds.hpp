// How far the nodes of one trampoline have moved from their flat grid positions, in the plate's
// own frame: the contact search (contact_term.hpp) uses these bounds to skip a trampoline the
// ball cannot reach and to shrink the index window of one it can.
#pragma once

#include "core/scene.hpp"
#include "core/state.hpp"

#include <vector>

namespace tramp {

struct DriftBounds {
    double in_plane_u = 0, in_plane_v = 0;  // largest |Δu|, |Δv| (m), if has_in_plane
    double normal_min = 0, normal_max = 0;  // range of w (m)
    // A ball far from the plate's slab needs only the normal range to be ruled out; the in-plane
    // part, three times the work, is then not folded.
    bool has_in_plane = true;
    bool operator==(const DriftBounds&) const = default;
};

// What a row fold needs of a trampoline, worked out once per model (ContactTerm keeps one per net).
struct PlateFrame {
    int n = 0;
    double spacing = 0, half_width = 0;  // m
    double cos_theta = 1, sin_theta = 0;
    bool rotated = false;  // theta_x ≠ 0
    Vec3 translation = Vec3::Zero();
    std::vector<double> flat_x;  // flat world x of each column (m)
    explicit PlateFrame(const TrampolineSpec& t);
};

// Folds row iy of a trampoline (its nodes start at `row_first_node` in `state`) into `bounds`,
// the in-plane part only if `in_plane` (which must match bounds.has_in_plane).
void fold_row_drift(const PlateFrame& frame, int iy, const State& state, int row_first_node, DriftBounds& bounds,
                    bool in_plane = true);

// Bounds of every node of a trampoline, whose nodes start at `node_offset`: one pass.
DriftBounds drift_bounds(const PlateFrame& frame, const State& state, int node_offset);

}  // namespace tramp
