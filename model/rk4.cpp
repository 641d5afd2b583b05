#include "model/rk4.hpp"

namespace tramp {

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
    state.ball_position += w * (k1_.ball_position_rate + 2 * k2_.ball_position_rate + 2 * k3_.ball_position_rate + k4_.ball_position_rate);
    state.ball_velocity += w * (k1_.ball_velocity_rate + 2 * k2_.ball_velocity_rate + 2 * k3_.ball_velocity_rate + k4_.ball_velocity_rate);
    state.time += dt;
}

}  // namespace tramp
