// velocity_verlet — kick (dt/2), drift (dt), kick (dt/2); the force after the drift is reused as
// the next step's first kick, so one force evaluation a step.
// Order 2 for position-dependent forces (springs, gravity, contact). The dashpot is evaluated at
// the half-step velocity, which makes its contribution first order.
//
// Stability: the force kept for the next step's first kick is the one after the drift, evaluated
// with the half-step velocity. So from one half-step velocity to the next, two half kicks make
//   u_{k+1/2} = u_{k−1/2} + h·a(x_k, u_{k−1/2}),  x_{k+1} = x_k + h·u_{k+1/2};
// on a damped mode x'' + 2γ·x' + ω²·x = 0 with state (x, u):
//   u' = (1 − 2γh)·u − ω²h·x,  x' = x + h·u'   — symplectic Euler's amplification matrix
//   [[1 − ω²h², h(1 − 2γh)], [−ω²h, 1 − 2γh]], hence its condition  ω²·h² + 2·(2γ)·h < 4, at the
//   box's corner dt < 4/(Γ + √(Γ² + 4Ω²)). (The full-step velocity v is u plus half a kick: it
//   does not change the eigenvalues.)
#pragma once

#include "model/integrators/integrator.hpp"

namespace tramp {

class VelocityVerlet final : public Integrator {
public:
    std::string name() const override { return "velocity_verlet"; }
    int order() const override { return 2; }
    void step(const ForceModel& model, double ball_inverse_mass, State& state, double dt) override;
    void reset() override { forces_valid_ = false; }
    // On (x, u), u the half-step velocity (see above).
    Eigen::Matrix2d amplification(const DampedMode& mode, double dt) const override;
    double stable_dt(const ModeBounds& bounds) const override { return leapfrog_dt(bounds.omega2(), bounds.damping); }

private:
    Forces forces_;
    bool forces_valid_ = false;  // `forces_` belong to the state as this scheme left it
};

}  // namespace tramp
