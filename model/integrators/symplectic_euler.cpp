#include "model/integrators/symplectic_euler.hpp"

namespace tramp {

namespace {

// Fixed nodes have inverse mass 0: their velocity stays 0 and their position is unchanged.
// (dt·F)·(1/m), the grouping of the other schemes' whole-array Eigen updates. The three axes in
// one loop, so the inverse mass is loaded once per node.
void kick_drift(int count, double dt, const double* __restrict fx, const double* __restrict fy,
                const double* __restrict fz, const double* __restrict inverse_mass, double* __restrict x,
                double* __restrict y, double* __restrict z, double* __restrict u, double* __restrict v,
                double* __restrict w) {
    for (int i = 0; i < count; ++i) {
        const double im = inverse_mass[i];
        u[i] += dt * fx[i] * im;
        v[i] += dt * fy[i] * im;
        w[i] += dt * fz[i] * im;
        x[i] += dt * u[i];
        y[i] += dt * v[i];
        z[i] += dt * w[i];
    }
}

void kick_drift(const ForceModel& model, int first, int count, double dt, const double* fx, const double* fy,
                const double* fz, State& s) {
    kick_drift(count, dt, fx, fy, fz, model.inverse_mass().data() + first, s.position.x.data() + first,
               s.position.y.data() + first, s.position.z.data() + first, s.velocity.x.data() + first,
               s.velocity.y.data() + first, s.velocity.z.data() + first);
}

}  // namespace

void SymplecticEuler::RowUpdate::consume_row(State& state, int first, int count, const double* fx, const double* fy,
                                             const double* fz) const {
    kick_drift(*model, first, count, dt, fx, fy, fz, state);
}

Eigen::Matrix2d SymplecticEuler::amplification(const DampedMode& mode, double h) const {
    const double w2 = mode.omega2(), damp = 1 - mode.two_gamma * h;
    Eigen::Matrix2d a;
    a << 1 - w2 * h * h, h * damp, -w2 * h, damp;
    return a;
}

void SymplecticEuler::RowUpdate::consume_ball(State& state, const Vec3& ball_force) const {
    state.ball_velocity += dt * ball_inverse_mass * ball_force;
    state.ball_position += dt * state.ball_velocity;
    state.time += dt;
}

bool SymplecticEuler::uses_row_sweep(const ForceModel& model) const {
    // Automatic passes honour a term the sweep does not know by taking the whole-net passes;
    // asking for the sweep by name with such a term is refused by the sweep itself.
    return passes_ == Passes::row_sweep ||
        (passes_ == Passes::automatic && sweeps_rows(model.node_count()) && model.row_sweep_covers_every_term());
}

void SymplecticEuler::step(const ForceModel& model, double ball_inverse_mass, State& state, double dt) {
    RowUpdate update;
    update.model = &model;
    update.dt = dt;
    update.ball_inverse_mass = ball_inverse_mass;
    if (uses_row_sweep(model)) {
        sweep_.run(model, state, update);
        update.consume_ball(state, sweep_.ball_force());
        return;
    }
    sweep_.forget_drift_bounds();
    model.evaluate(state, forces_);
    kick_drift(model, 0, model.node_count(), dt, forces_.node.x.data(), forces_.node.y.data(), forces_.node.z.data(),
               state);
    update.consume_ball(state, forces_.ball);
}

void SymplecticEuler::advance(const ForceModel& model, double ball_inverse_mass, State& state, double dt, long steps) {
    // The sweep asked for by name takes two steps per pass at any size (the tests' small nets).
    if (uses_row_sweep(model) && (passes_ == Passes::row_sweep || model.node_count() >= kTwoStepNodes)) {
        RowUpdate update;
        update.model = &model;
        update.dt = dt;
        update.ball_inverse_mass = ball_inverse_mass;
        for (; steps >= 2; steps -= 2) sweep_.run_two_steps(model, state, update);
    }
    for (; steps > 0; --steps) step(model, ball_inverse_mass, state, dt);
}

}  // namespace tramp
