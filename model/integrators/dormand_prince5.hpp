// dormand_prince5 — the fifth-order solution of Dormand and Prince's 5(4) pair (the "DOPRI5" of
// ODE solvers) at a fixed step, on (x, v): six force evaluations a step (the pair's seventh
// stage serves only its error estimate, which nothing here uses). contact_events' step in flight;
// not in the integrator list of its own.
//
// Why this method: on a scene whose flight is a barely damped vibration of the net (see
// contact_events.hpp) its error per evaluation is far below rk4's: with it in flight at dt 2e-3
// (3 evaluations per ms) seed_drop's apex_1 and both contact durations come within 8e-6 of the
// converged truth, with rk4 at 5e-4 (8 per ms) within 6e-5.
//
// Stability: one step on y' = λy is y ← R(hλ)·y with R(z) = Σ_{k≤5} z^k/k! + z⁶/600 (bᵀA⁵·1 =
// 1/600, computed from the tableau by stability_coefficients()). Its region reaches 3.31 along the
// negative real axis but only 1.00 along the imaginary one (|R(iy)| ≤ 1 for y ≤ 0.997): a fifth-
// order method's error term z⁶/3600 damps the imaginary axis near 0, but less far than rk4's
// 2.83. Over the scene's box of modes the test is polynomial_stability.hpp's.
#pragma once

#include "model/integrators/derivative.hpp"
#include "model/integrators/integrator.hpp"

#include <array>

namespace tramp {

class DormandPrince5 final : public Integrator {
public:
    static constexpr int kStages = 6;

    std::string name() const override { return "dormand_prince5"; }
    int order() const override { return 5; }
    void step(const ForceModel& model, double ball_inverse_mass, State& state, double dt) override;
    Eigen::Matrix2d amplification(const DampedMode& mode, double dt) const override;
    double stable_dt(const ModeBounds& bounds) const override;

    // The coefficients of R(z), c_k = bᵀ·A^(k−1)·1 (c_0 = 1), from the tableau itself.
    static Eigen::VectorXd stability_coefficients();

private:
    Forces forces_;
    std::array<Derivative, kStages> k_;
    State stage_;
};

}  // namespace tramp
