#include "model/integrators/contact_substep.hpp"

#include "model/integrators/stability.hpp"

#include <algorithm>
#include <cmath>

namespace tramp {

int ContactSubstep::substeps(const Scene& scene, double dt) {
    if (!scene.ball) return 1;
    const double omega_contact = std::sqrt(omega2_contact_pair(scene, 1 / scene.ball->mass));
    return std::max(1, static_cast<int>(std::ceil(dt * omega_contact / kContactResolution)));
}

Eigen::Matrix2d ContactSubstep::amplification(const DampedMode& mode, double dt) const {
    return base_.amplification({mode.omega2_links, 0, mode.two_gamma}, dt);
}

double ContactSubstep::stable_dt(const ModeBounds& bounds) const {
    const double sliver = bounds.omega2_contact > 0
        ? kContactResolution * kContactResolution * bounds.omega2_contact / bounds.omega2_contact_pair
        : 0.0;
    return leapfrog_dt(bounds.omega2_links, bounds.damping, 4.0 - sliver);
}

void ContactSubstep::step(const ForceModel& model, double ball_inverse_mass, State& state, double dt) {
    // Contact can begin within this step if a node is closer to the ball's surface than the ball
    // travels in two steps, plus a twentieth of the radius for the nodes' own motion.
    const Scene& scene = model.scene();
    const double margin = scene.ball ? 2 * dt * state.ball_velocity.norm() + 0.05 * scene.ball->radius : 0;
    const int count = model.contact_within_reach(state, margin) ? substeps(scene, dt) : 1;
    const double start = state.time;
    for (int i = 0; i < count; ++i) base_.step(model, ball_inverse_mass, state, dt / count);
    state.time = start + dt;
}

}  // namespace tramp
