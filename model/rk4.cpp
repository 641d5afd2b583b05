#include "model/rk4.hpp"

#include <algorithm>
#include <cmath>
#include <complex>

namespace tramp {

namespace {

std::complex<double> rk4_factor(std::complex<double> z) {
    return 1.0 + z * (1.0 + z * (0.5 + z * (1.0 / 6 + z / 24.0)));
}

// |R| ≤ 1 on the boundary of h·S (upper half; R has real coefficients, so the lower half mirrors it).
bool stable_on_box(double h, double omega, double damping) {
    constexpr int kPoints = 2000;
    constexpr double kSlack = 1e-12;  // |R(iy)| rounds to 1 ± 1e-16 near y = 0
    auto fine = [&](std::complex<double> lambda) { return std::abs(rk4_factor(h * lambda)) <= 1 + kSlack; };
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

Eigen::Matrix2d Rk4::amplification(const DampedMode& mode, double h) const {
    Eigen::Matrix2d j;
    j << 0, 1, -mode.omega2(), -mode.two_gamma;
    const Eigen::Matrix2d z = h * j;
    const Eigen::Matrix2d i = Eigen::Matrix2d::Identity();
    return i + z * (i + z * (0.5 * i + z * (i / 6 + z / 24.0)));
}

double Rk4::stable_dt(const ModeBounds& bounds) const {
    const double omega = std::sqrt(bounds.omega2()), damping = bounds.damping;
    if (!std::isfinite(omega) || !std::isfinite(damping)) return 0;
    if (omega == 0 && damping == 0) return INFINITY;
    // Each extent alone bounds h from above: 2√2/Ω and 2.79/Γ.
    double unstable = std::min(omega > 0 ? 2.9 / omega : INFINITY, damping > 0 ? 2.8 / damping : INFINITY);
    double stable = 0;
    while (unstable - stable > 1e-6 * unstable) {
        const double middle = 0.5 * (stable + unstable);
        (stable_on_box(middle, omega, damping) ? stable : unstable) = middle;
    }
    return stable;
}

void Rk4::step(const ForceModel& model, double ball_inverse_mass, State& state, double dt) {
    evaluate_derivative(model, ball_inverse_mass, state, forces_, k1_);
    add_scaled(state, k1_, dt / 2, stage_);
    evaluate_derivative(model, ball_inverse_mass, stage_, forces_, k2_);
    add_scaled(state, k2_, dt / 2, stage_);
    evaluate_derivative(model, ball_inverse_mass, stage_, forces_, k3_);
    add_scaled(state, k3_, dt, stage_);
    evaluate_derivative(model, ball_inverse_mass, stage_, forces_, k4_);
    const double w = dt / 6;
    auto combine = [w](Eigen::ArrayXd& y, const Eigen::ArrayXd& a, const Eigen::ArrayXd& b, const Eigen::ArrayXd& c,
                       const Eigen::ArrayXd& d) { y += w * (a + 2 * b + 2 * c + d); };
    combine(state.position.x, k1_.position_rate.x, k2_.position_rate.x, k3_.position_rate.x, k4_.position_rate.x);
    combine(state.position.y, k1_.position_rate.y, k2_.position_rate.y, k3_.position_rate.y, k4_.position_rate.y);
    combine(state.position.z, k1_.position_rate.z, k2_.position_rate.z, k3_.position_rate.z, k4_.position_rate.z);
    combine(state.velocity.x, k1_.velocity_rate.x, k2_.velocity_rate.x, k3_.velocity_rate.x, k4_.velocity_rate.x);
    combine(state.velocity.y, k1_.velocity_rate.y, k2_.velocity_rate.y, k3_.velocity_rate.y, k4_.velocity_rate.y);
    combine(state.velocity.z, k1_.velocity_rate.z, k2_.velocity_rate.z, k3_.velocity_rate.z, k4_.velocity_rate.z);
    state.ball_position +=
        w * (k1_.ball_position_rate + 2 * k2_.ball_position_rate + 2 * k3_.ball_position_rate + k4_.ball_position_rate);
    state.ball_velocity +=
        w * (k1_.ball_velocity_rate + 2 * k2_.ball_velocity_rate + 2 * k3_.ball_velocity_rate + k4_.ball_velocity_rate);
    state.time += dt;
}

}  // namespace tramp
