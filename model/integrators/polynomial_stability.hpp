// The stability of an explicit Runge–Kutta method on the scene's box of modes, from its stability
// polynomial R (one step on y' = λy is y ← R(hλ)·y).
//
// On a damped mode x'' + 2γ·x' + ω²·x = 0, i.e. y' = J·y with J = [[0, 1], [−ω², −2γ]], one step is
// y ← R(hJ)·y, so the amplification matrix is R(hJ) and its eigenvalues are R(hλ) at the roots
// λ = −γ ± √(γ² − ω²). Over the box [0, Ω²] × [0, Γ] the roots fill
// S = {|λ| ≤ Ω, −Γ/2 ≤ Re λ ≤ 0} ∪ [−Γ, 0] (complex roots have modulus ω and real part −γ; real
// roots lie in [−2γ, 0]); S is star-shaped about 0, so the largest stable h is the largest with
// |R| ≤ 1 on the boundary of h·S (R is a polynomial: its modulus peaks on the boundary), found by
// bisection on a dense sampling of that boundary.
#pragma once

#include "model/integrators/stability.hpp"

#include <Eigen/Core>

#include <complex>
#include <functional>

namespace tramp {

using StabilityPolynomial = std::function<std::complex<double>(std::complex<double>)>;

// Largest h with |R(hλ)| ≤ 1 on S, bisected to 1e-6 relative from above `unstable_omega_h`/Ω and
// `unstable_damping_h`/Γ (a little past the region's extents along the imaginary and the real
// axis, each of which alone bounds h). 0 for non-finite bounds, infinite for no modes at all.
double polynomial_stable_dt(const ModeBounds& bounds, const StabilityPolynomial& factor, double unstable_omega_h,
                            double unstable_damping_h);

// R(hJ) of one damped mode for R(z) = Σ coefficients[k]·z^k.
Eigen::Matrix2d polynomial_amplification(const DampedMode& mode, double h, const Eigen::VectorXd& coefficients);

}  // namespace tramp
