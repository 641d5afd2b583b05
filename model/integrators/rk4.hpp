// rk4 — the classical fourth-order Runge–Kutta method on (x, v): four force evaluations a step.
// Order 4. It damps oscillations slightly near its limit, so energy drifts down.
//
// Stability: on a damped mode x'' + 2γ·x' + ω²·x = 0, i.e. y' = J·y with J = [[0, 1], [−ω², −2γ]],
// one step is y' = R(hJ)·y with R(z) = 1 + z + z²/2 + z³/6 + z⁴/24, so the amplification matrix is
// R(hJ) and its eigenvalues are R(hλ) at the roots λ = −γ ± √(γ² − ω²). Stable iff |R(hλ)| ≤ 1 at
// both: ω·h ≤ 2√2 ≈ 2.83 without dashpots (the imaginary-axis extent of the region), 2γ·h ≤ 2.785
// without springs (its real-axis extent). Over the scene's box of modes the roots fill
// S = {|λ| ≤ Ω, −Γ/2 ≤ Re λ ≤ 0} ∪ [−Γ, 0] (complex roots have modulus ω and real part −γ; real
// roots lie in [−2γ, 0]); S is star-shaped about 0, so the largest stable dt is the largest h with
// |R| ≤ 1 on the boundary of h·S (R is a polynomial: its modulus peaks on the boundary), found by
// bisection on a dense sampling of that boundary.
#pragma once

#include "model/integrators/derivative.hpp"
#include "model/integrators/integrator.hpp"

namespace tramp {

class Rk4 final : public Integrator {
public:
    // The region holds the left half-disk |z| ≤ 2.6, Re z ≤ 0 (its boundary comes nearest 0 at
    // 2.61, off the axes): h·max(Ω, Γ) ≤ 2.6 is stable on any box of modes, with no bisection.
    static constexpr double kHalfDiskRadius = 2.6;

    std::string name() const override { return "rk4"; }
    int order() const override { return 4; }
    void step(const ForceModel& model, double ball_inverse_mass, State& state, double dt) override;
    Eigen::Matrix2d amplification(const DampedMode& mode, double dt) const override;
    double stable_dt(const ModeBounds& bounds) const override;

private:
    Forces forces_;
    Derivative k1_, k2_, k3_, k4_;
    State stage_;
};

}  // namespace tramp
