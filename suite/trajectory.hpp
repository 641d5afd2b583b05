// What a dynamic run records at every step: the ball and the contact and energy observables,
// the same for every engine.
#pragma once

#include "core/scene.hpp"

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
};

using Trajectory = std::vector<Sample>;

}  // namespace tramp
