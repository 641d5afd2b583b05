// contact_events (model/contact_events.hpp): the instants a contact begins and ends are located
// inside the step, and the seed drop's first bounce and both contacts come within 1e-4 of a
// reference computed independently (suite/truth_run: rk4 on a fine grid with every kink
// bisected onto, not this scheme's regula falsi).
#include "model/contact_events.hpp"
#include "model/model_engine.hpp"
#include "suite/metrics.hpp"
#include "suite/truth_run.hpp"

#include <gtest/gtest.h>

#include <cmath>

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
    ModelEngine engine(c.scene, run);
    Trajectory t;
    auto take = [&] {
        const State& s = engine.state();
        Sample sample{s.time, s.ball_position, s.ball_velocity, engine.contacts().nodes, 0, 0, false};
        sample.contact_change_time = engine.contact_change_time();
        t.push_back(sample);
    };
    take();
    const long steps = std::lround(c.run.duration / dt);
    for (long k = 0; k < steps; ++k) {
        engine.step();
        take();
    }
    return t;
}

double first_contact_time(const Trajectory& t) {
    for (const Sample& s : t)
        if (s.contacts > 0) return s.phase_time();
    return NAN;
}

TEST(ContactEvents, TheFirstContactIsLocatedInsideItsStep) {
    CaseSpec c = seed_drop();
    c.run.duration = 1.1;
    const double dt = 1e-3;
    const Trajectory events = run_engine(c, "contact_events", dt);
    const double located = first_contact_time(events);
    // The reference lands a sample on the instant to 2^-30 of its 1e-4 s step.
    const double reference = first_contact_time(truth_run(c, {1e-4, Vec3::Zero()}));
    // Before the touch the ball falls freely (rk4 is exact on a parabola) onto a net whose flight
    // rk4 follows to ~1e-9 m: the instants agree to far below 1e-7 s, while the sample that first
    // sees the contact is up to a whole dt (1e-3 s) late.
    EXPECT_NEAR(located, reference, 1e-7);
    const Trajectory plain = run_engine(c, "rk4", dt);
    EXPECT_GT(std::abs(first_contact_time(plain) - reference), 1e-5);  // the sample time alone is not enough
}

TEST(ContactEvents, SeedDropFirstBounceAndBothContactsWithinOneInTenThousand) {
    const CaseSpec c = seed_drop();
    const Metrics reference = dynamic_metrics(truth_run(c, {6.103515625e-5, Vec3::Zero()}));
    // dt 5e-4: measured 6.0e-7 (apex_1), 3.1e-7 and 2.6e-5 (the contact durations) against the
    // converged truth (tramp sweep, issue 15); the reference run itself is within ~1e-6 of it
    // (its rung of the truth ladder). The target is 1e-4 on all three.
    const Metrics events = dynamic_metrics(run_engine(c, "contact_events", 5e-4));
    for (const char* name : {"apex_1", "contact_duration_1", "contact_duration_2"}) {
        const double want = *find_metric(reference, name), got = *find_metric(events, name);
        EXPECT_LE(std::abs(got - want) / std::abs(want), 1e-4) << name << ": " << got << " against " << want;
    }
}

TEST(ContactEvents, InFlightAStepIsRk4s) {
    // Far from any node the scheme is plain rk4: the same bits.
    CaseSpec c = seed_drop();
    c.scene.ball->position = Vec3(0, 0, 100);
    c.run.duration = 0.05;
    const Trajectory events = run_engine(c, "contact_events", 1e-3), plain = run_engine(c, "rk4", 1e-3);
    ASSERT_EQ(events.size(), plain.size());
    for (std::size_t i = 0; i < events.size(); ++i) EXPECT_EQ(events[i].position, plain[i].position) << i;
}

}  // namespace
}  // namespace tramp
