// What a dynamic run records at every step: the ball and the contact and energy observables,
// the same for every engine.
#pragma once

#include "core/scene.hpp"

#include <cmath>
#include <vector>

namespace tramp {

struct Sample {
    double time = 0;  // s
    Vec3 position = Vec3::Zero();  // ball centre (m)
    Vec3 velocity = Vec3::Zero();  // m/s
    int contacts = 0;  // nodes within the ball radius
    int first_trampoline = -1;  // lowest trampoline index among them
    double energy = 0;  // J, kinetic + gravitational + spring + penalty
    bool behind_net = false;  // ball_behind_net() at this state
    // Where the engine located, inside the step that ended here, the last instant the contact
    // began or ended (s); NaN when it did not, and the phase then begins at `time`.
    double contact_change_time = NAN;
    // The free net's probe node along its normal from flat (m; core/observables.hpp probe_node);
    // NaN when the scene has none.
    double probe_w = NAN;
    double phase_time() const { return std::isnan(contact_change_time) ? time : contact_change_time; }
};

using Trajectory = std::vector<Sample>;

}  // namespace tramp
