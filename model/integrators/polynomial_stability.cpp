#include "model/integrators/polynomial_stability.hpp"

#include <algorithm>
#include <cmath>

namespace tramp {

namespace {

// |R| ≤ 1 on the boundary of h·S (upper half; R has real coefficients, so the lower half mirrors it).
bool stable_on_box(const StabilityPolynomial& factor, double h, double omega, double damping) {
    constexpr int kPoints = 2000;
    constexpr double kSlack = 1e-12;  // |R(iy)| rounds to 1 ± 1e-16 near y = 0
    auto fine = [&](std::complex<double> lambda) { return std::abs(factor(h * lambda)) <= 1 + kSlack; };
    const double half = 0.5 * damping;
    // Imaginary axis 0 … iΩ.
    for (int k = 0; k <= kPoints; ++k)
        if (!fine({0, omega * k / kPoints})) return false;
    // Arc |λ| = Ω from the imaginary axis to Re λ = −Γ/2 (or to the real axis).
    const double pi = 3.14159265358979323846;
    const double end = half < omega ? pi / 2 + std::asin(half / omega) : pi;
    for (int k = 0; k <= kPoints; ++k) {
        const double angle = pi / 2 + (end - pi / 2) * k / kPoints;
        if (!fine(std::polar(omega, angle))) return false;
    }
    // Re λ = −Γ/2 from the arc down to the real axis.
    if (half < omega) {
        const double top = std::sqrt(omega * omega - half * half);
        for (int k = 0; k <= kPoints; ++k)
            if (!fine({-half, top * k / kPoints})) return false;
    }
    // Real roots out to −Γ (beyond the disk's −Ω when Γ is large).
    const double from = std::min(half, omega);
    for (int k = 0; k <= kPoints; ++k)
        if (!fine({-(from + (damping - from) * k / kPoints), 0})) return false;
    return true;
}

}  // namespace

double polynomial_stable_dt(const ModeBounds& bounds, const StabilityPolynomial& factor, double unstable_omega_h,
                            double unstable_damping_h) {
    const double omega = std::sqrt(bounds.omega2()), damping = bounds.damping;
    if (!std::isfinite(omega) || !std::isfinite(damping)) return 0;
    if (omega == 0 && damping == 0) return INFINITY;
    double unstable = std::min(omega > 0 ? unstable_omega_h / omega : INFINITY,
                               damping > 0 ? unstable_damping_h / damping : INFINITY);
    double stable = 0;
    while (unstable - stable > 1e-6 * unstable) {
        const double middle = 0.5 * (stable + unstable);
        (stable_on_box(factor, middle, omega, damping) ? stable : unstable) = middle;
    }
    return stable;
}

Eigen::Matrix2d polynomial_amplification(const DampedMode& mode, double h, const Eigen::VectorXd& coefficients) {
    Eigen::Matrix2d j;
    j << 0, 1, -mode.omega2(), -mode.two_gamma;
    const Eigen::Matrix2d z = h * j;
    // Horner: c0 + z·(c1 + z·(c2 + …)).
    Eigen::Matrix2d r = coefficients[coefficients.size() - 1] * Eigen::Matrix2d::Identity();
    for (Eigen::Index k = coefficients.size() - 2; k >= 0; --k)
        r = coefficients[k] * Eigen::Matrix2d::Identity() + z * r;
    return r;
}

}  // namespace tramp
