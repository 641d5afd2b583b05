// adaptive (model/integrators/adaptive.hpp): its trial is Dormand–Prince 5's step to the bit (so
// it has that method's tested order), its dense output is the pair's fourth-order extension, its
// error follows the tolerance, it locates the first contact inside a sample interval and a graze's
// start and end inside their steps, at a loosest tolerance its step reaches its stability cap and
// the run stays bounded, and the traits call it error-controlled as it calls itself.
#include "model/integrators/adaptive.hpp"

#include "core/observables.hpp"
#include "model/model_engine.hpp"
#include "runs/metrics.hpp"
#include "tables/case_table.hpp"
#include "tests/support/check_rows.hpp"
#include "tests/support/model_samples.hpp"
#include "tests/support/test_scenes.hpp"
#include "truth/truth_run.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace tramp {
namespace {

CaseSpec seed_drop(double duration) {
    CaseSpec c;
    c.name = "seed_drop";
    c.scene.trampolines = {TrampolineSpec{}};
    c.scene.ball = BallSpec{};
    c.run.duration = duration;
    c.run.integrator = "adaptive";
    return c;
}

Trajectory run_adaptive(const CaseSpec& c, double dt, double tolerance) {
    RunSettings run = c.run;
    run.dt = dt, run.tolerance = tolerance;
    return test::model_samples(c.scene, run);
}

// The seed net shaken, the ball resting on it: a state whose every force term acts.
State shaken_in_contact(const Scene& s) {
    State y = test::shaken_state(s, 7, 0.05);
    y.ball_position = Vec3(0.1, 0, s.ball->radius - 0.05);
    y.ball_velocity = Vec3(0, 0, -1);
    return y;
}

double largest_difference(const State& a, const State& b) {
    const double nodes =
        std::max({(a.position.z - b.position.z).abs().maxCoeff(), (a.position.x - b.position.x).abs().maxCoeff(),
                  (a.velocity.z - b.velocity.z).abs().maxCoeff()});
    return std::max({nodes, (a.ball_position - b.ball_position).norm(), (a.ball_velocity - b.ball_velocity).norm()});
}

TEST(Adaptive, ATrialIsDormandPrince5sStepToTheBit) {
    const Scene s = test::seed_scene(true);
    const ForceModel model(s, 1);
    const State y0 = shaken_in_contact(s);
    State fixed = y0, trial;
    DormandPrince5().step(model, model.ball_inverse_mass(), fixed, 1e-4);
    DormandPrince54 pair;
    pair.trial(model, model.ball_inverse_mass(), y0, 1e-4, 1e-6, trial);
    EXPECT_EQ(largest_difference(fixed, trial), 0.0);
    EXPECT_EQ(pair.evaluations(), DormandPrince54::kStages);
}

TEST(Adaptive, EveryTrialButTheFirstReusesAStageAndCostsSix) {
    // First same as last: a retried trial (rejected or narrowed) reuses its start's stage, and a
    // trial after an accepted one takes that one's last stage as its first, still Dormand–Prince
    // 5's step from there to the bit.
    const Scene s = test::seed_scene(true);
    const ForceModel model(s, 1);
    const double inverse_mass = model.ball_inverse_mass();
    const State y0 = shaken_in_contact(s);
    DormandPrince54 pair;
    State y1, next;
    pair.trial(model, inverse_mass, y0, 2e-4, 1e-6, y1);
    pair.trial(model, inverse_mass, y0, 1e-4, 1e-6, y1);
    EXPECT_EQ(pair.evaluations(), DormandPrince54::kStages + 6);
    pair.accept();
    pair.trial(model, inverse_mass, y1, 1e-4, 1e-6, next);
    EXPECT_EQ(pair.evaluations(), DormandPrince54::kStages + 2 * 6);
    State fixed = y1;
    DormandPrince5().step(model, inverse_mass, fixed, 1e-4);
    EXPECT_EQ(largest_difference(fixed, next), 0.0);
}

TEST(Adaptive, TheDenseOutputIsFourthOrder) {
    // Mid-step error of the dense output against a reference of 64 fixed steps: the fourth-order
    // extension's local error is O(h⁵), so halving h divides it by 2⁵ (the cubic Hermite
    // interpolant alone would be O(h⁴), 2⁴). h from 2e-4 s (ω_p·h = 0.2 on the stiffest term).
    const Scene s = test::seed_scene(true);
    const ForceModel model(s, 1);
    const State y0 = shaken_in_contact(s);
    auto mid_step_error = [&](double h) {
        DormandPrince54 pair;
        State end, mid;
        pair.trial(model, model.ball_inverse_mass(), y0, h, 1e-6, end);
        pair.dense(y0, end, 0.5, mid);
        State reference = y0;
        for (int k = 0; k < 64; ++k) DormandPrince5().step(model, model.ball_inverse_mass(), reference, h / 128);
        return largest_difference(mid, reference);
    };
    const double coarse = mid_step_error(2e-4), fine = mid_step_error(1e-4);
    // ±0.4: the pre-asymptotic drift of an observed order at ω·h ≤ 0.2 (measured within 0.2).
    EXPECT_NEAR(std::log2(coarse / fine), 5.0, 0.4) << coarse << " " << fine;
}

TEST(Adaptive, TheErrorFollowsTheTolerance) {
    // The ball's state after its first bounce (1.5 s) against a run at 1e-10: a thousandfold
    // tighter tolerance gives a far smaller error (at least 20×: the error is not proportional to
    // the tolerance, measured 60×, 3.1e-5 against 5.2e-7), and each is within 100× its tolerance
    // (measured 0.3× and 5×; 0.6–7× on the seed drop's metrics, docs/integrators.md).
    const CaseSpec c = seed_drop(1.5);
    const Sample reference = run_adaptive(c, 1e-2, 1e-10).back();
    auto error = [&](double tolerance) {
        const Sample s = run_adaptive(c, 1e-2, tolerance).back();
        return (s.position - reference.position).norm();
    };
    const double loose = error(1e-4), tight = error(1e-7);
    EXPECT_LT(tight, loose / 20) << loose << " " << tight;
    EXPECT_LT(loose, 100 * 1e-4);
    EXPECT_LT(tight, 100 * 1e-7);
}

// cases.csv's untuned_drop: a net without dashpots (scenes.csv's untuned) hit after 0.15 s held.
CaseSpec untuned_drop(double duration) {
    CaseSpec c;
    c.name = "untuned_drop";
    c.scene.trampolines = {TrampolineSpec{11, 0.7, 0.23, 830, 0, 0.3, 0.2, Vec3(0.1, -0.2, 0.3)}};
    c.scene.ball = BallSpec{0.6, 0.9, Vec3(0.2, -0.1, 3), Vec3(0.3, 0.2, -1), 0.15, 3.3e5};
    c.scene.gravity = 7.1;
    c.run.duration = duration;
    c.run.integrator = "adaptive";
    return c;
}

TEST(Adaptive, OnANetWithoutDashpotsTheFlightsErrorIsHeldAsTheContacts) {
    // Nothing damps the undamped net's vibration error of the flight before the first touch, so
    // it enters the rebound: the ball after it (0.9 s) against a run at 1e-10 stays within 10×
    // the tolerance (the target docs/integrators.md states for the metrics). Measured 0.37× at
    // both tolerances; 10× and 37× with the flight held to the whole tolerance.
    const CaseSpec c = untuned_drop(0.9);
    const Sample reference = run_adaptive(c, 1e-2, 1e-10).back();
    for (double tolerance : {1e-4, 1e-6}) {
        const Sample s = run_adaptive(c, 1e-2, tolerance).back();
        EXPECT_LT((s.position - reference.position).norm(), 10 * tolerance) << tolerance;
    }
}

TEST(Adaptive, TheFirstContactIsLocatedInsideTheSampleInterval) {
    CaseSpec c = seed_drop(1.1);
    const double located = test::first_contact_time(run_adaptive(c, 1e-3, 1e-8));
    // Against the truth's stepper (a sample on the instant to 2^-30 of its 1e-4 s step): the
    // crossing is located to 1e-12 of its step on the dense output, so what is left is the
    // trajectory's own error at 1e-8 (measured 9.4e-11 s; 1e-9 s is ten times that); a sample time
    // alone misses it by up to dt.
    EXPECT_NEAR(located, test::first_contact_time(truth_run(c, {1e-4, Vec3::Zero()})), 1e-9);
    EXPECT_GT(std::abs(located - std::round(located / 1e-3) * 1e-3), 1e-9) << "located, not a sample time";
}

TEST(Adaptive, AGrazesDurationRunsBetweenItsLocatedCrossings) {
    // seed_four's second contact, a 10 ms graze of trampoline 1: its start and end are crossings
    // located inside steps that end up to kSliver of a step past them. Against the truth's stepper
    // (within 3e-12 s here: its runs at 5e-5 and 2.5e-5 s agree to that), the duration from the
    // located crossings is off by 1.3e-10 s at 1e-7 and 3.0e-11 s at 1e-8 (measured); the ends of
    // the steps past them leave a floor of 2.6e-9 and 2.5e-9 s. 5e-10 s is 4× the first and a fifth
    // of the floor.
    CaseSpec c = load_cases(test::kCasesFolder).find("seed_four");
    c.run.duration = 2.0, c.run.integrator = "adaptive";  // past the graze (t = 1.94 … 1.95 s)
    const double truth = *find_metric(dynamic_metrics(truth_run(c, {5e-5, Vec3::Zero()})), "contact_duration_2");
    for (double tolerance : {1e-7, 1e-8}) {
        const Metrics m = dynamic_metrics(run_adaptive(c, 1e-3, tolerance));
        EXPECT_NEAR(*find_metric(m, "contact_duration_2"), truth, 5e-10) << tolerance;
    }
}

TEST(Adaptive, TheSamplingDoesNotChangeTheSteps) {
    // The steps follow the error alone, and a sample is read off them: the same state at 1.5 s
    // sampled every 1e-3 s or every 1e-2 s (equal to round-off in the dense output's θ).
    const CaseSpec c = seed_drop(1.5);
    const Sample every_ms = run_adaptive(c, 1e-3, 1e-6).back(), every_10ms = run_adaptive(c, 1e-2, 1e-6).back();
    EXPECT_LT((every_ms.position - every_10ms.position).norm(), 1e-12);
}

TEST(Adaptive, AtItsLoosestToleranceAHeavyBallOnAStiffPenaltyStaysBounded) {
    // A ball ten times the seed's onto a ten times stiffer penalty: 10 s of bounces stay finite
    // and the energy never grows (the engine's guard throws on a blow-up). In flight only the cap
    // limits the step.
    CaseSpec c = seed_drop(10);
    c.scene.ball->mass = 10, c.scene.ball->contact_stiffness = 1e6;
    RunSettings run = c.run;
    run.dt = 1e-2, run.tolerance = kLoosestTolerance;
    ModelEngine engine(c.scene, run);
    EXPECT_NO_THROW(for (int k = 0; k < 1000; ++k) engine.step());
    const auto& adaptive = dynamic_cast<const Adaptive&>(engine.integrator());
    EXPECT_LE(adaptive.longest_step(), adaptive.step_cap(false) * (1 + 1e-12));
    EXPECT_GT(adaptive.longest_step(), 0.5 * adaptive.step_cap(false));  // the cap, not the error, binds
    EXPECT_LE(energy(c.scene, engine.state()).total(), 1.001 * energy(c.scene, initial_state(c.scene)).total());
}

TEST(Adaptive, TheTraitsSayWhichSchemesAreErrorControlledAsTheSchemesDo) {
    // core/engine_names.hpp's flag is what a study reads before any engine is built; each scheme
    // the model makes says the same of itself.
    for (const IntegratorTraits& i : engine_traits(EngineId::model).integrators)
        EXPECT_EQ(i.error_controlled, make_integrator(std::string(i.name))->error_controlled()) << i.name;
}

TEST(Adaptive, ItCountsItsStepsAndEvaluations) {
    CaseSpec c = seed_drop(1.5);
    RunSettings run = c.run;
    run.tolerance = 1e-6;
    ModelEngine engine(c.scene, run);
    for (int k = 0; k < 1500; ++k) engine.step();
    const auto work = engine.work();
    ASSERT_TRUE(work.has_value());
    // Six evaluations a trial (accepted, rejected or narrowed: the seventh is the next one's
    // first) and one more at each restart: at least six a step, plus the first.
    EXPECT_GE(work->force_evaluations, 6 * work->steps + 1);
    EXPECT_GT(work->steps, 0);
    EXPECT_FALSE(ModelEngine(c.scene, test::run_with_dt(1e-3)).work().has_value());
}

}  // namespace
}  // namespace tramp
