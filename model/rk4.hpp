// rk4 — the classical fourth-order Runge–Kutta method on (x, v): four force evaluations a step.
// Order 4. Stable for ω_max·dt < 2√2 ≈ 2.83 on an undamped oscillator (the imaginary-axis
// extent of its stability region); it damps oscillations slightly there, so energy drifts down.
#pragma once

#include "model/derivative.hpp"
#include "model/integrator.hpp"

namespace tramp {

class Rk4 final : public Integrator {
public:
    std::string name() const override { return "rk4"; }
    int order() const override { return 4; }
    double stability_limit() const override { return 2.0 * 1.4142135623730951; }
    void step(const ForceModel& model, double ball_inverse_mass, State& state, double dt) override;

private:
    Forces forces_;
    Derivative k1_, k2_, k3_, k4_;
    State stage_;
};

}  // namespace tramp
