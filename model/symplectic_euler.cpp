#include "model/symplectic_euler.hpp"

namespace tramp {

void SymplecticEuler::step(const ForceModel& model, double ball_inverse_mass, State& state, double dt) {
    model.evaluate(state, forces_);
    const Eigen::ArrayXd& inverse_mass = model.inverse_mass();
    // Fixed nodes have inverse mass 0: their velocity stays 0 and their position is unchanged.
    state.velocity.x += dt * forces_.node.x * inverse_mass;
    state.velocity.y += dt * forces_.node.y * inverse_mass;
    state.velocity.z += dt * forces_.node.z * inverse_mass;
    state.position.x += dt * state.velocity.x;
    state.position.y += dt * state.velocity.y;
    state.position.z += dt * state.velocity.z;
    state.ball_velocity += dt * ball_inverse_mass * forces_.ball;
    state.ball_position += dt * state.ball_velocity;
    state.time += dt;
}

}  // namespace tramp
