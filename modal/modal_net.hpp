// The state of every net of a scene held in modal coordinates: per net, each mode's displacement
// from the static sag and its rate, in x, y and z (one column each), from which the node
// positions and velocities are rebuilt as r = r_rest + V·q, ṙ = V·q̇ (modal/net_modes.hpp).
#pragma once

#include "core/state.hpp"
#include "modal/net_modes.hpp"

#include <Eigen/Core>

#include <vector>

namespace tramp {

struct ModalCoordinates {
    NetModes modes;
    Eigen::MatrixXd q, rate;  // F × 3: modal displacement (m) and its rate (m/s), per world axis
};

// Every net of `scene` with its modes, started from `state` (the flat net at rest, usually).
std::vector<ModalCoordinates> modal_coordinates(const Scene& scene, const State& state);

// Writes the free nodes' positions and velocities of `nets` into `state` (fixed nodes untouched).
void write_nodes(const std::vector<ModalCoordinates>& nets, State& state);

}  // namespace tramp
