// The state's time derivative (ẋ = v, v̇ = F/m) and the state arithmetic multi-stage integrators
// need. Fixed nodes and a held ball have inverse mass 0 and zero velocity, so every stage leaves
// them where they are.
#pragma once

#include "core/state.hpp"
#include "model/forces.hpp"

namespace tramp {

struct Derivative {
    NodeArrays position_rate;  // m/s
    NodeArrays velocity_rate;  // m/s²
    Vec3 ball_position_rate = Vec3::Zero();
    Vec3 ball_velocity_rate = Vec3::Zero();
};

void evaluate_derivative(const ForceModel& model, double ball_inverse_mass, const State& state, Forces& scratch,
                         Derivative& out);

// out = base + h·d (positions and velocities; time untouched). out may be base: each element is
// read before it is written.
void add_scaled(const State& base, const Derivative& d, double h, State& out);

}  // namespace tramp
