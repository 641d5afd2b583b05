// symplectic_euler — the seed's scheme (spec §2): every force from the state at t, then every free
// velocity U += dt·F/m, then every position X += dt·U with the new velocity.
// Order 1. Stable for ω_max·dt < 2 on an undamped oscillator.
//
// Each row is updated as soon as its forces are complete (row_sweep.hpp), which changes nothing
// in the arithmetic: a row's forces come from rows that have not moved yet.
#pragma once

#include "model/integrator.hpp"
#include "model/row_sweep.hpp"

namespace tramp {

class SymplecticEuler final : public Integrator {
public:
    std::string name() const override { return "symplectic_euler"; }
    int order() const override { return 1; }
    double stability_limit() const override { return 2.0; }
    void step(const ForceModel& model, double ball_inverse_mass, State& state, double dt) override;
    void reset() override { sweep_.forget_drift_bounds(); }

private:
    struct RowUpdate final : RowForceConsumer {
        const ForceModel* model = nullptr;
        double dt = 0;   // s
        void consume_row(State& state, int first_node, int count, const double* fx, const double* fy,
                         const double* fz) const override;
    };
    RowSweep sweep_;
};

}  // namespace tramp
