// Converged references by Richardson extrapolation: a metric computed at dt, dt/2, dt/4
// gives the observed order p = log2((f₄ − f₂)/(f₂ − f₁)) (f₁ at the finest dt), the extrapolated
// value f₁ + (f₁ − f₂)/(2ᵖ − 1), and the grid convergence index GCI = 1.25·|f₁ − f₂|/(2ᵖ − 1),
// an error estimate of the finest value (Roache). When the three values do not converge
// monotonically, no order can be observed: the reference is the finest value and its error
// estimate the full last change |f₁ − f₂|, never smaller than what was seen.
#pragma once

#include <optional>

namespace tramp {

struct Extrapolation {
    double value = 0;  // the reference
    double error_estimate = 0;  // absolute, of `value`
    std::optional<double> observed_order;  // empty when convergence is not monotone
};

// Values at dt (coarse), dt/2 (medium), dt/4 (fine).
Extrapolation richardson(double coarse, double medium, double fine);

}  // namespace tramp
