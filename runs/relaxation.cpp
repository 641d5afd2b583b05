#include "runs/relaxation.hpp"

#include "core/observables.hpp"

#include <algorithm>
#include <cmath>

namespace tramp {

namespace {

double kinetic_energy(const Scene& scene, const State& s) {
    double energy = 0;
    int offset = 0;
    for (const auto& t : scene.trampolines) {
        const int nodes = t.node_count();
        energy += 0.5 * t.node_mass *
            (s.velocity.x.segment(offset, nodes).square() + s.velocity.y.segment(offset, nodes).square() +
             s.velocity.z.segment(offset, nodes).square())
                .sum();
        offset += nodes;
    }
    if (scene.ball) energy += 0.5 * scene.ball->mass * s.ball_velocity.squaredNorm();
    return energy;
}

double max_speed(const State& s) {
    const double node2 = (s.velocity.x.square() + s.velocity.y.square() + s.velocity.z.square()).maxCoeff();
    return std::sqrt(std::max(node2, s.ball_velocity.squaredNorm()));
}

}  // namespace

RelaxationResult relax(Engine& engine, long max_steps, double speed_tolerance, StageHeartbeat* heartbeat) {
    engine.release_ball_now();
    RelaxationResult result;
    const double initial_energy = energy(engine.scene(), engine.state()).total();
    double previous_energy = 0;
    bool just_reset = true;
    long steps_without_contact = 0;
    // The kinetic energies the resets remove (J): the highest so far, and the lowest since it. From
    // rest the peaks first grow as the net starts to swing, so progress counts only after the highest.
    double highest_peak = 0, lowest_peak = 0;
    long resets = 0, lowest_peak_reset = 0;  // resets so far; at the last halving (or highest peak)
    for (result.steps = 1; result.steps <= max_steps; ++result.steps) {
        engine.step();
        if (heartbeat) heartbeat->step(result.steps);
        const State& s = engine.state();
        result.max_speed = max_speed(s);
        // Every 256 steps, as engine `model` looks: a blow-up grows by orders of magnitude in that many.
        if (!std::isfinite(result.max_speed) ||
            (result.steps % 256 == 0 && energy_ran_away(initial_energy, energy(engine.scene(), s).total()))) {
            result.diverged = true;
            return result;
        }
        // Right after a reset the speed is dt·|F|/m: below the tolerance only at equilibrium.
        if (result.max_speed < speed_tolerance) {
            result.converged = true;
            return result;
        }
        // A ball out of contact for a simulated second has rolled off or fallen through: there is
        // no resting state to find.
        if (engine.scene().ball) {
            steps_without_contact = engine.contacts().nodes > 0 ? 0 : steps_without_contact + 1;
            if (steps_without_contact * engine.dt() > 1.0) {
                result.ball_left_the_net = true;
                return result;
            }
        }
        const double energy = kinetic_energy(engine.scene(), s);
        if (!just_reset && energy < previous_energy) {
            ++resets;
            if (previous_energy > highest_peak)
                highest_peak = lowest_peak = previous_energy, lowest_peak_reset = resets;
            else if (previous_energy < 0.5 * lowest_peak)
                lowest_peak = previous_energy, lowest_peak_reset = resets;
            if (resets - lowest_peak_reset > std::max(kStallResets, lowest_peak_reset)) {
                result.stalled = true;
                return result;
            }
            engine.remove_kinetic_energy();
            just_reset = true;
            previous_energy = 0;
            continue;
        }
        just_reset = false;
        previous_energy = energy;
    }
    result.steps = max_steps;
    return result;
}

}  // namespace tramp
