// contact_events (model/integrators/contact_events.hpp): the instants a contact begins and ends are located
// inside the step, and the seed drop's first bounce and both contacts come within 1e-4 of a
// reference computed independently (truth/truth_run: rk4 on a fine grid with every kink
// bisected onto, not this scheme's regula falsi).
#include "model/integrators/contact_events.hpp"

#include "model/integrators/rk4.hpp"
#include "model/model_engine.hpp"
#include "runs/metrics.hpp"
#include "tests/support/model_samples.hpp"
#include "truth/truth_run.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>

namespace tramp {
namespace {

CaseSpec seed_drop() {
    CaseSpec c;
    c.name = "seed_drop";
    c.scene.trampolines = {TrampolineSpec{}};
    c.scene.ball = BallSpec{};
    c.run.duration = 3.0;
    return c;
}

// Every step of an engine as a sample, with the located instant of a contact change.
Trajectory run_engine(const CaseSpec& c, const std::string& integrator, double dt) {
    RunSettings run = c.run;
    run.dt = dt;
    run.integrator = integrator;
    return test::model_samples(c.scene, run);
}

TEST(ContactEvents, TheFirstContactIsLocatedInsideItsStep) {
    CaseSpec c = seed_drop();
    c.run.duration = 1.1;
    const double dt = 1e-3;
    const Trajectory events = run_engine(c, "contact_events", dt);
    const double located = test::first_contact_time(events);
    // The reference lands a sample on the instant to 2^-30 of its 1e-4 s step.
    const double reference = test::first_contact_time(truth_run(c, {1e-4, Vec3::Zero()}));
    // Before the touch the ball falls freely (both schemes are exact on a parabola) onto a net whose
    // flight both follow to ~1e-9 m: the instants agree to far below 1e-7 s, while the sample that
    // first sees the contact is up to a whole dt (1e-3 s) late.
    EXPECT_NEAR(located, reference, 1e-7);
    const Trajectory plain = run_engine(c, "rk4", dt);
    EXPECT_GT(std::abs(test::first_contact_time(plain) - reference), 1e-5);  // the sample time alone is not enough
}

// The traits table (core/engine_names.hpp) names the schemes that locate a contact change; over the
// seed drop's first touch exactly those yield a located instant, and the others leave it NaN.
TEST(ContactEvents, TheSchemesThatLocateContactChangesAreThoseTheTraitsName) {
    CaseSpec c = seed_drop();
    c.run.duration = 1.1;
    for (const IntegratorTraits& i : engine_traits(EngineId::model).integrators) {
        const Trajectory t = run_engine(c, std::string(i.name), 1e-3);
        ASSERT_GT(test::first_contact_time(t), 0) << i.name << ": the ball touches within the run";
        const bool located =
            std::any_of(t.begin(), t.end(), [](const Sample& s) { return !std::isnan(s.contact_change_time); });
        EXPECT_EQ(located, i.locates_contact_changes) << i.name;
    }
}

TEST(ContactEvents, SeedDropFirstBounceAndBothContactsWithinOneInTenThousand) {
    const CaseSpec c = seed_drop();
    const Metrics reference = dynamic_metrics(truth_run(c, {6.103515625e-5, Vec3::Zero()}));
    // dt 2e-3, seed_drop_events' dt: measured 2.1e-6 (apex_1), 6.5e-7 and 7.9e-6 (the contact
    // durations) against the converged truth (tramp sweep --case seed_drop_events); the reference run
    // itself is within ~1e-6 of it (its rung of the truth ladder). The target is 1e-4 on all three.
    const Metrics events = dynamic_metrics(run_engine(c, "contact_events", 2e-3));
    for (const char* name : {"apex_1", "contact_duration_1", "contact_duration_2"}) {
        const double want = *find_metric(reference, name), got = *find_metric(events, name);
        EXPECT_LE(std::abs(got - want) / std::abs(want), 1e-4) << name << ": " << got << " against " << want;
    }
}

TEST(ContactEvents, Rk4sRegionHoldsTheHalfDiskTheSubstepIsCheckedAgainst) {
    // R(z) = 1 + z + z²/2 + z³/6 + z⁴/24 is analytic, so |R| ≤ 1 on the half-disk's boundary (the
    // arc and the imaginary segment) puts the whole half-disk inside the region.
    auto r = [](std::complex<double> z) { return 1.0 + z + z * z / 2.0 + z * z * z / 6.0 + z * z * z * z / 24.0; };
    const double rho = Rk4::kHalfDiskRadius, pi = std::acos(-1.0);
    for (int k = 0; k <= 1000; ++k) {
        EXPECT_LE(std::abs(r(std::polar(rho, pi / 2 + pi / 2 * k / 1000))), 1 + 1e-12) << k;
        EXPECT_LE(std::abs(r({0, rho * k / 1000})), 1 + 1e-12) << k;
    }
    // … and it is nearly the largest: 2% wider and the arc leaves the region.
    bool leaves = false;
    for (int k = 0; k <= 1000; ++k) leaves |= std::abs(r(std::polar(1.02 * rho, pi / 2 + pi / 2 * k / 1000))) > 1;
    EXPECT_TRUE(leaves);
}

TEST(ContactEvents, TheSubstepIsTheResolutionOrHalfRk4sLimitWhicheverIsSmaller) {
    // The half-disk shortcut gives the same substep as the bisection: on the seed (the resolution
    // decides), and on a stiff, heavily damped net where rk4's limit does.
    CaseSpec c = seed_drop();
    auto direct = [](const Scene& s) {
        const double omega_pair = std::sqrt(omega2_contact_pair(s, 1 / s.ball->mass));
        return std::min(ContactEvents::kContactResolution / omega_pair, 0.5 * Rk4().stable_dt(mode_bounds(s)));
    };
    EXPECT_EQ(ContactEvents::contact_substep(c.scene), direct(c.scene));
    EXPECT_EQ(ContactEvents::contact_substep(c.scene),
              ContactEvents::kContactResolution / std::sqrt(omega2_contact_pair(c.scene, 1 / c.scene.ball->mass)));
    c.scene.trampolines[0].damping = 2000;
    c.scene.ball->contact_stiffness = 1e3;
    EXPECT_EQ(ContactEvents::contact_substep(c.scene), direct(c.scene));
    EXPECT_LT(ContactEvents::contact_substep(c.scene),
              ContactEvents::kContactResolution / std::sqrt(omega2_contact_pair(c.scene, 1 / c.scene.ball->mass)));
}

TEST(ContactEvents, InFlightAStepIsDormandPrince5s) {
    // Far from any node the scheme is one Dormand–Prince step of dt: the same bits, net and ball.
    CaseSpec c = seed_drop();
    c.scene.ball->position = Vec3(0, 0, 100);
    RunSettings run = c.run;
    run.dt = 1e-3;
    run.integrator = "contact_events";
    ModelEngine engine(c.scene, run);
    const ForceModel model(c.scene);
    State state = initial_state(c.scene);
    DormandPrince5 dp5;
    for (int k = 0; k < 50; ++k) {
        engine.step();
        dp5.step(model, 1 / c.scene.ball->mass, state, run.dt);
        ASSERT_EQ(engine.state().ball_position, state.ball_position) << k;
        for (int i = 0; i < state.position.size(); ++i)
            ASSERT_EQ(engine.state().position.at(i), state.position.at(i)) << "step " << k << ", node " << i;
    }
}

}  // namespace
}  // namespace tramp
