#include "model/symplectic_euler.hpp"

namespace tramp {

void SymplecticEuler::step(const ForceModel& model, double ball_inverse_mass, State& state, double dt) {
    model.evaluate(state, forces_);
    const Eigen::ArrayXd& inverse_mass = model.inverse_mass();
    const int nodes = model.node_count();
    const int threads = nodes >= 20000 ? model.threads() : 1;   // as in LinkTerm
    // Fixed nodes have inverse mass 0: their velocity stays 0 and their position is unchanged.
    auto update_slice = [&](int k) {
        const int begin = nodes * k / threads, count = nodes * (k + 1) / threads - begin;
        auto update = [&](Eigen::ArrayXd& x, Eigen::ArrayXd& v, const Eigen::ArrayXd& f) {
            v.segment(begin, count) += dt * f.segment(begin, count) * inverse_mass.segment(begin, count);
            x.segment(begin, count) += dt * v.segment(begin, count);
        };
        update(state.position.x, state.velocity.x, forces_.node.x);
        update(state.position.y, state.velocity.y, forces_.node.y);
        update(state.position.z, state.velocity.z, forces_.node.z);
    };
    if (threads == 1) {
        update_slice(0);   // no OpenMP runtime entry for one thread (see LinkTerm)
    } else {
#pragma omp parallel for num_threads(threads) schedule(static)
        for (int k = 0; k < threads; ++k) update_slice(k);
    }
    state.ball_velocity += dt * ball_inverse_mass * forces_.ball;
    state.ball_position += dt * state.ball_velocity;
    state.time += dt;
}

}  // namespace tramp
