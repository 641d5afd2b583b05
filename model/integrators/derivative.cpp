#include "model/integrators/derivative.hpp"

namespace tramp {

void evaluate_derivative(const ForceModel& model, double ball_inverse_mass, const State& state, Forces& scratch,
                         Derivative& out) {
    model.evaluate(state, scratch);
    const Eigen::ArrayXd& inverse_mass = model.inverse_mass();
    out.position_rate = state.velocity;
    out.velocity_rate.x = scratch.node.x * inverse_mass;
    out.velocity_rate.y = scratch.node.y * inverse_mass;
    out.velocity_rate.z = scratch.node.z * inverse_mass;
    out.ball_position_rate = state.ball_velocity;
    out.ball_velocity_rate = ball_inverse_mass * scratch.ball;
}

void add_scaled(const State& base, const Derivative& d, double h, State& out) {
    out.position.x = base.position.x + h * d.position_rate.x;
    out.position.y = base.position.y + h * d.position_rate.y;
    out.position.z = base.position.z + h * d.position_rate.z;
    out.velocity.x = base.velocity.x + h * d.velocity_rate.x;
    out.velocity.y = base.velocity.y + h * d.velocity_rate.y;
    out.velocity.z = base.velocity.z + h * d.velocity_rate.z;
    out.ball_position = base.ball_position + h * d.ball_position_rate;
    out.ball_velocity = base.ball_velocity + h * d.ball_velocity_rate;
}

}  // namespace tramp
