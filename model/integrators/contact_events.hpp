// contact_events — a fifth-order Runge–Kutta step (Dormand–Prince, dormand_prince5.hpp) at the
// case's dt in flight; within reach of contact, rk4 substeps that step onto every instant a node
// enters or leaves the ball.
//
// Why. The penalty contact is the stiffest term of a scene (ω_p = √(k_c·(1/m_node + 1/m_ball)),
// 1049 rad/s for the seed against 200 rad/s for its links), and its force k_c·(R − |X − C|) is
// continuous but its derivative jumps when a node crosses the ball's surface. A substep across
// that instant has an error that depends erratically on where in the substep the kink falls, so
// contact_substep's errors scatter instead of shrinking (seed_drop apex_1 6e-4 at dt 1e-3, 7e-4 at
// 2.5e-4), and a contact's start and end are known only to the sample, a whole dt. Here a substep
// that changes any node's contact bit (|X − C| ≤ R, the test of docs/physics.md) is narrowed to
// end just past the first crossing (regula falsi on that node's gap |X − C| − R), so every kink
// falls on a substep boundary and the substeps keep rk4's order; the instant the ball's contact
// began or ended is known inside the step (contact_change_time), not rounded to a sample.
//
// Why high order in flight: the dashpots act along the links, so a flat net's transverse
// vibration is barely damped (the seed net released flat still moves its centre at 0.3 m/s when
// the ball arrives at t = 1 s), and the phase a scheme gives that vibration over the flight
// decides the impact. With velocity Verlet in flight seed_drop's apex_1 is 4e-4 off at dt 1e-3;
// with rk4 at dt 5e-4 (8 force evaluations per ms) contact_duration_2 is 6e-5 off; with
// Dormand–Prince at dt 2e-3 (3 per ms) 8e-6 (tramp sweep --case seed_drop; the first two are
// variants not kept). Within reach rk4 stays: it costs less there for the same error
// (seed_offcentre at dt 1e-3: 12.6× the seed scheme's CPU, against 22× with Dormand–Prince
// substeps of ω_p·h = 0.2; both within 1.4e-5).
//
// Order 5: the substeps within reach have a fixed length, not a fraction of dt, so what changes
// with dt is the flight's error, of Dormand–Prince's order (the Order test measures it). The
// substep is h ≤ kContactResolution/ω_p, and at most half rk4's limit on the scene's bounds.
// Within reach: a node within R + 2·dt·|V| + 0.05·R of the ball's centre (contact_substep's reach:
// contact may begin within the step).
//
// Stability: in flight a step is Dormand–Prince's on the links alone (polynomial_stability.hpp:
// |R(hλ)| ≤ 1 at both roots of every mode of the box with the contact left out); the substeps are
// inside rk4's region on the whole scene by construction.
#pragma once

#include "model/integrators/dormand_prince5.hpp"
#include "model/integrators/integrator.hpp"
#include "model/integrators/rk4.hpp"

#include <cmath>
#include <vector>

namespace tramp {

class ContactEvents final : public Integrator {
public:
    // Largest ω_p·h of the substeps within reach of contact.
    static constexpr double kContactResolution = 0.1;
    // A crossing is narrowed to this fraction of its substep, in at most this many rk4 trials: the
    // kink is then crossed within a sliver whose O(sliver²) error is far below the scheme's.
    static constexpr double kCrossingTolerance = 1e-7;
    static constexpr int kCrossingIterations = 12;

    std::string name() const override { return "contact_events"; }
    int order() const override { return 5; }
    void step(const ForceModel& model, double ball_inverse_mass, State& state, double dt) override;
    // Dormand–Prince's on the links (the contact is substepped), on (x, u).
    Eigen::Matrix2d amplification(const DampedMode& mode, double dt) const override;
    double stable_dt(const ModeBounds& bounds) const override;
    double contact_change_time() const override { return contact_change_time_; }

    // The substep (s) within reach of contact in this scene.
    static double contact_substep(const Scene& scene);

private:
    // trial_ = one rk4 step of h from `from`, and the nodes in contact there.
    void trial_step(const ForceModel& model, double ball_inverse_mass, const State& from, double h);
    // The substep from `from` (contacts in_now_) over `span` changed a contact (trial_,
    // in_trial_): narrows it to end just past the first crossing, leaving that state in trial_;
    // returns its length (s).
    double locate_crossing(const ForceModel& model, double ball_inverse_mass, const State& from, double span);
    void substep_within_reach(const ForceModel& model, double ball_inverse_mass, State& state, double dt);

    DormandPrince5 dp5_;  // flight
    Rk4 rk4_;  // substeps within reach
    State trial_, probe_;
    std::vector<int> in_now_, in_trial_, in_probe_;
    double substep_ = 0;  // s, contact_substep() of the scene of substep_model_
    const ForceModel* substep_model_ = nullptr;
    double contact_change_time_ = NAN;
};

}  // namespace tramp
