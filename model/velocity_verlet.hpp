// velocity_verlet — kick (dt/2), drift (dt), kick (dt/2); the force after the drift is reused as
// the next step's first kick, so one force evaluation a step.
// Order 2 for position-dependent forces (springs, gravity, contact). The dashpot is evaluated at
// the half-step velocity, which makes its contribution first order. Stable for ω_max·dt < 2.
#pragma once

#include "model/integrator.hpp"

namespace tramp {

class VelocityVerlet final : public Integrator {
public:
    std::string name() const override { return "velocity_verlet"; }
    int order() const override { return 2; }
    double stability_limit() const override { return 2.0; }
    void step(const ForceModel& model, double ball_inverse_mass, State& state, double dt) override;
    void reset() override { forces_valid_ = false; }

private:
    Forces forces_;
    bool forces_valid_ = false;   // `forces_` belong to the state as this scheme left it
};

}  // namespace tramp
