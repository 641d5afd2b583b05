// symplectic_euler — the seed's scheme (spec §2): every force from the state at t, then every free
// velocity U += dt·F/m, then every position X += dt·U with the new velocity.
// Order 1. Stable for ω_max·dt < 2 on an undamped oscillator.
#pragma once

#include "model/integrator.hpp"

namespace tramp {

class SymplecticEuler final : public Integrator {
public:
    std::string name() const override { return "symplectic_euler"; }
    int order() const override { return 1; }
    double stability_limit() const override { return 2.0; }
    void step(const ForceModel& model, double ball_inverse_mass, State& state, double dt) override;

private:
    Forces forces_;
};

}  // namespace tramp
