// How far the nodes of one trampoline have moved from their flat grid positions, in the plate's
// own frame: the contact search (contact_term.hpp) uses these bounds to skip a trampoline the
// ball cannot reach and to shrink the index window of one it can.
#pragma once

#include "model/scene.hpp"
#include "model/state.hpp"

namespace tramp {

struct DriftBounds {
    double in_plane_u = 0, in_plane_v = 0;   // largest |Δu|, |Δv| (m)
    double normal_min = 0, normal_max = 0;   // range of w (m)
    bool operator==(const DriftBounds&) const = default;
};

// What a row fold needs of a trampoline, worked out once (the rotation's cosine and sine).
struct PlateFrame {
    int n = 0;
    double u0 = 0, spacing = 0;   // local u of ix = 0, grid spacing (m)
    double half_width = 0;        // m
    double cos_theta = 1, sin_theta = 0;
    Vec3 translation = Vec3::Zero();
    explicit PlateFrame(const TrampolineSpec& t);
};

// Folds row iy of a trampoline (its nodes start at `row_first_node` in `state`) into `bounds`.
void fold_row_drift(const PlateFrame& frame, int iy, const State& state, int row_first_node, DriftBounds& bounds);

// Bounds of every node of trampoline `t`, whose nodes start at `node_offset`: one pass.
DriftBounds drift_bounds(const TrampolineSpec& t, const State& state, int node_offset);

}  // namespace tramp
