#include "model/symplectic_euler.hpp"

namespace tramp {

namespace {

// Fixed nodes have inverse mass 0: their velocity stays 0 and their position is unchanged.
// (dt·F)·(1/m), the grouping of the other schemes' whole-array Eigen updates.
void kick_drift(int count, double dt, const double* __restrict force, const double* __restrict inverse_mass,
                double* __restrict position, double* __restrict velocity) {
    for (int i = 0; i < count; ++i) {
        velocity[i] += dt * force[i] * inverse_mass[i];
        position[i] += dt * velocity[i];
    }
}

}  // namespace

void SymplecticEuler::RowUpdate::consume_row(State& state, int first, int count, const double* fx, const double* fy,
                                             const double* fz) const {
    const double* inverse_mass = model->inverse_mass().data() + first;
    kick_drift(count, dt, fx, inverse_mass, state.position.x.data() + first, state.velocity.x.data() + first);
    kick_drift(count, dt, fy, inverse_mass, state.position.y.data() + first, state.velocity.y.data() + first);
    kick_drift(count, dt, fz, inverse_mass, state.position.z.data() + first, state.velocity.z.data() + first);
}

void SymplecticEuler::step(const ForceModel& model, double ball_inverse_mass, State& state, double dt) {
    Vec3 ball_force;
    const bool row_sweep = passes_ == Passes::row_sweep ||
                           (passes_ == Passes::automatic && model.node_count() >= kRowSweepNodes);
    if (row_sweep) {
        RowUpdate update;
        update.model = &model;
        update.dt = dt;
        sweep_.run(model, state, update);
        ball_force = sweep_.ball_force();
    } else {
        sweep_.forget_drift_bounds();
        model.evaluate(state, forces_);
        const int nodes = model.node_count();
        const double* inverse_mass = model.inverse_mass().data();
        kick_drift(nodes, dt, forces_.node.x.data(), inverse_mass, state.position.x.data(), state.velocity.x.data());
        kick_drift(nodes, dt, forces_.node.y.data(), inverse_mass, state.position.y.data(), state.velocity.y.data());
        kick_drift(nodes, dt, forces_.node.z.data(), inverse_mass, state.position.z.data(), state.velocity.z.data());
        ball_force = forces_.ball;
    }
    state.ball_velocity += dt * ball_inverse_mass * ball_force;
    state.ball_position += dt * state.ball_velocity;
    state.time += dt;
}

}  // namespace tramp
