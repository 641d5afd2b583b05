#include "model/integrators/contact_events.hpp"

#include "model/contact_term.hpp"
#include "model/integrators/crossing_bracket.hpp"
#include "model/integrators/rk4.hpp"
#include "model/integrators/stability.hpp"

#include <algorithm>
#include <iterator>

namespace tramp {

namespace {

// |X − C| − R of node i (m): negative inside the ball.
double gap(const State& s, int node, double radius) { return (s.position.at(node) - s.ball_position).norm() - radius; }

}  // namespace

double ContactEvents::contact_substep(const Scene& scene) {
    const double omega_pair = std::sqrt(omega2_contact_pair(scene, 1 / scene.ball->mass));
    const double resolved = kContactResolution / omega_pair;
    // Half rk4's limit on the whole scene, contact included: the half-disk bound first, as it
    // decides most scenes without the limit's bisection (which costs a millisecond, inside the
    // run's integration time).
    const ModeBounds bounds = mode_bounds(scene);
    const double modes = std::max(std::sqrt(bounds.omega2()), bounds.damping);
    if (resolved <= 0.5 * Rk4::kHalfDiskRadius / modes) return resolved;
    return std::min(resolved, 0.5 * Rk4().stable_dt(bounds));
}

Eigen::Matrix2d ContactEvents::amplification(const DampedMode& mode, double dt) const {
    return dp5_.amplification({mode.omega2_links, 0, mode.two_gamma}, dt);
}

double ContactEvents::stable_dt(const ModeBounds& bounds) const {
    ModeBounds links = bounds;
    links.omega2_contact = 0;  // the substeps resolve the contact
    return dp5_.stable_dt(links);
}

void ContactEvents::trial_step(const ForceModel& model, double ball_inverse_mass, const State& from, double h) {
    trial_ = from;
    rk4_.step(model, ball_inverse_mass, trial_, h);
    model.contact()->nodes_within(trial_, 0.0, in_trial_);
}

double ContactEvents::locate_crossing(const ForceModel& model, double ball_inverse_mass, const State& from,
                                      double span) {
    const double radius = model.scene().ball->radius;
    // The node whose secant crossing comes first brackets the instant: its gap changes sign
    // between 0 (from) and span (trial_).
    std::vector<int> changed;
    std::set_symmetric_difference(in_now_.begin(), in_now_.end(), in_trial_.begin(), in_trial_.end(),
                                  std::back_inserter(changed));
    int node = changed.front();
    double first = 2;
    for (int i : changed) {
        const double a = gap(from, i, radius), b = gap(trial_, i, radius);
        const double fraction = a == b ? 1.0 : a / (a - b);
        if (fraction < first) first = fraction, node = i;
    }
    // The bracket's upper end is always a state on the changed side, kept in trial_.
    CrossingBracket b{0, span, gap(from, node, radius), gap(trial_, node, radius)};
    for (int k = 0; k < kCrossingIterations && b.hi - b.lo > kCrossingTolerance * span; ++k) {
        // Equal gaps: the node lies on the ball's surface to round-off at both ends (the contact
        // test compares |X − C|², the gap |X − C| − R, and they part within an ulp), as the loaded
        // problem's four corner nodes do at release; its kink is at the bracket's start already.
        if (b.gap_lo == b.gap_hi) break;
        const double at = b.probe();
        probe_ = from;
        rk4_.step(model, ball_inverse_mass, probe_, at);
        model.contact()->nodes_within(probe_, 0.0, in_probe_);
        const bool changed = in_probe_ != in_now_;
        b.narrow(at, gap(probe_, node, radius), changed);
        if (changed) {
            std::swap(trial_, probe_);
            std::swap(in_trial_, in_probe_);
        }
    }
    return b.hi;
}

void ContactEvents::substep_within_reach(const ForceModel& model, double ball_inverse_mass, State& state, double dt) {
    if (substep_model_ != &model) substep_ = contact_substep(model.scene()), substep_model_ = &model;
    const double start = state.time;
    model.contact()->nodes_within(state, 0.0, in_now_);
    // A step that ends in contact began its contact phase at the first touch within it, one that
    // ends in flight began its flight at the last parting: a flight between them, shorter than a
    // step, is chatter the contact phase takes in (docs/metrics.md).
    double first_touch = NAN, last_parting = NAN;
    double elapsed = 0;
    while (dt - elapsed > 1e-12 * dt) {
        // What is left in equal substeps of at most substep_, so the step ends on t + dt.
        const double left = dt - elapsed;
        const double span = left / std::ceil(left / substep_ * (1 - 1e-12));
        trial_step(model, ball_inverse_mass, state, span);
        const double taken = in_trial_ == in_now_ ? span : locate_crossing(model, ball_inverse_mass, state, span);
        const bool was_in_contact = !in_now_.empty();
        std::swap(state, trial_);
        std::swap(in_now_, in_trial_);
        elapsed = dt - elapsed - taken < 1e-12 * dt ? dt : elapsed + taken;
        state.time = start + elapsed;
        if (!was_in_contact && !in_now_.empty() && std::isnan(first_touch)) first_touch = state.time;
        if (was_in_contact && in_now_.empty()) last_parting = state.time;
    }
    contact_change_time_ = in_now_.empty() ? last_parting : first_touch;
}

void ContactEvents::step(const ForceModel& model, double ball_inverse_mass, State& state, double dt) {
    contact_change_time_ = NAN;
    const double start = state.time;
    const Scene& scene = model.scene();
    const double reach = scene.ball ? 2 * dt * state.ball_velocity.norm() + 0.05 * scene.ball->radius : 0;
    if (model.contact_within_reach(state, reach)) {
        substep_within_reach(model, ball_inverse_mass, state, dt);
    } else {
        dp5_.step(model, ball_inverse_mass, state, dt);
    }
    state.time = start + dt;
}

}  // namespace tramp
