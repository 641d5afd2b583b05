// Quantities every engine is judged by, computed by one definition from a State (docs/metrics.md), so
// the model and Bullet are measured the same way.
#pragma once

#include "core/scene.hpp"
#include "core/state.hpp"

namespace tramp {

struct ContactCount {
    int nodes = 0;  // nodes of any trampoline with |X − C| ≤ ball_radius
    int first_trampoline = -1;  // lowest trampoline index with a node in contact, −1 if none
};

// Brute force over every node: the reference definition (the model's own contact term finds the
// same nodes through its search window; a test holds the two equal).
ContactCount count_contacts(const Scene& scene, const State& state);

// Whether the ball's centre is behind a net: inside a plate's footprint and below (along its
// normal) the lowest of the four nodes of the grid cell it is over. A ball held or thrown back by
// the net stays in front of that cell; one that punched or slipped through is behind it.
bool ball_behind_net(const Scene& scene, const State& state);

struct Energy {
    double kinetic = 0;  // nodes and ball (J)
    double gravitational = 0;  // free nodes and ball, m·g·z with z = 0 as reference (J)
    double spring = 0;  // ½·k·(L − L0)² over every link (J)
    double penalty = 0;  // ½·k_c·(r − |X − C|)² over nodes in contact (J)
    double total() const { return kinetic + gravitational + spring + penalty; }
};

// `nodes_in_contact` is the count of nodes within the ball's radius when the caller already has it
// (a sample has): with none the penalty is 0 without testing a node, as the test would find.
Energy energy(const Scene& scene, const State& state, int nodes_in_contact = -1);

// Runaway, not dynamics: a total energy gain above 100 times the energy scale (|E(0)| + 1 J). No
// stable step on these scenes gains more than a fraction of E(0) (max_energy_gain is bounded by
// 0.2 on the hard cases), while a blow-up grows by orders of magnitude within a few steps, so the
// factor only decides how early it is caught. Engine `model` stops a run on it, relaxation too.
constexpr bool energy_ran_away(double initial_energy_J, double energy_J) {
    constexpr double kRunawayFactor = 100.0;
    const double scale = initial_energy_J < 0 ? -initial_energy_J + 1.0 : initial_energy_J + 1.0;
    return energy_J - initial_energy_J > kRunawayFactor * scale;
}

// Displacement of every node of trampoline t along its plate normal, from its flat position (m).
Eigen::ArrayXd normal_displacement(const Scene& scene, const State& state, int trampoline);

// The probe of a free net's motion (docs/metrics.md, `probe_w_k`): node (ix 1, iy 2) of
// trampoline 0, off the square's four axes of symmetry (both midlines and both diagonals) from
// n = 6 on, so its motion holds the modes a node on an axis does not see. Its index into the node
// arrays, or −1 when there is none: the scene has a ball (the net is not free) or trampoline 0
// has n < 6 (every free node then lies on an axis).
int probe_node(const Scene& scene);

// The probe's displacement along the plate normal from its flat position (m); NaN without one.
double probe_displacement(const Scene& scene, const State& state);

}  // namespace tramp
