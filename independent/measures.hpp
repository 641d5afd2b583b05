// What the independent engine reads off one state, by its own reading of docs/metrics.md: which
// nodes touch the ball (|X − C| ≤ R), the energy, and whether the ball is behind a net.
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

}  // namespace tramp::independent
