#include "model/integrators/velocity_verlet.hpp"

namespace tramp {

namespace {

void kick(const ForceModel& model, double ball_inverse_mass, const Forces& f, double h, State& s) {
    const Eigen::ArrayXd& inverse_mass = model.inverse_mass();
    s.velocity.x += h * f.node.x * inverse_mass;
    s.velocity.y += h * f.node.y * inverse_mass;
    s.velocity.z += h * f.node.z * inverse_mass;
    s.ball_velocity += h * ball_inverse_mass * f.ball;
}

}  // namespace

Eigen::Matrix2d VelocityVerlet::amplification(const DampedMode& mode, double h) const {
    const double w2 = mode.omega2(), damp = 1 - mode.two_gamma * h;
    Eigen::Matrix2d a;
    a << 1 - w2 * h * h, h * damp, -w2 * h, damp;
    return a;
}

void VelocityVerlet::step(const ForceModel& model, double ball_inverse_mass, State& state, double dt) {
    if (!forces_valid_) model.evaluate(state, forces_);
    kick(model, ball_inverse_mass, forces_, dt / 2, state);
    state.position.x += dt * state.velocity.x;
    state.position.y += dt * state.velocity.y;
    state.position.z += dt * state.velocity.z;
    state.ball_position += dt * state.ball_velocity;
    model.evaluate(state, forces_);
    kick(model, ball_inverse_mass, forces_, dt / 2, state);
    state.time += dt;
    forces_valid_ = true;
}

}  // namespace tramp
