// What the independent engine reads off one state, by its own reading of docs/metrics.md: which
// nodes touch the ball (|X − C| ≤ R), the energy, whether the ball is behind a net, and a free
// net's probe.
#pragma once

#include "independent/derivative.hpp"
#include "independent/net_layout.hpp"

#include <vector>

namespace tramp::independent {

// The nodes within the ball's radius: a flag per node, their number and the lowest trampoline
// among them (−1 for none).
struct Touching {
    std::vector<char> in_contact;
    int count = 0;
    int first_trampoline = -1;
};

Touching touching(const NetLayout& layout, const Ball& ball, const StateVector& y);

// The signed gap |X_i − C| − R of node `i`: ≤ 0 in contact.
double gap(const NetLayout& layout, const Ball& ball, const StateVector& y, int i);

// Kinetic + gravitational (z = 0 as reference) + spring + penalty energy (J).
double energy(const NetLayout& layout, const std::optional<Ball>& ball, double gravity, const StateVector& y);

// The ball centre lies inside some net's footprint (|u|, |v| ≤ h) and below the lowest local w of
// the four corners of the cell it is over, cell indices clamped to the grid.
bool behind_a_net(const NetLayout& layout, const StateVector& y);

// A free net's probe (docs/metrics.md, a free net's metrics): node (ix 1, iy 2) of trampoline 0 in
// a scene without a ball whose trampoline 0 has n ≥ 6; −1 where there is none.
int free_net_probe(const NetLayout& layout, bool has_ball);

// The three coordinates of the state vector `y` from `offset` on: a node's position at 3·i, the
// ball's at StateLayout::ball_offset(), a velocity at the velocity offsets.
Eigen::Vector3d point(const StateVector& y, int offset);

// The displacement (m) of node `probe` along trampoline 0's normal from its flat position, which
// lies in the plate (local w = 0): its local w.
double probe_w(const NetLayout& layout, int probe, const StateVector& y);

}  // namespace tramp::independent
