#include "model/integrators/rk4.hpp"

#include "model/integrators/polynomial_stability.hpp"

#include <algorithm>
#include <cmath>
#include <complex>

namespace tramp {

namespace {

std::complex<double> rk4_factor(std::complex<double> z) {
    return 1.0 + z * (1.0 + z * (0.5 + z * (1.0 / 6 + z / 24.0)));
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
    // Each extent alone bounds h from above: 2√2/Ω and 2.79/Γ.
    return polynomial_stable_dt(bounds, rk4_factor, 2.9, 2.8);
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
