// The coverage of the scene features (validation/coverage_features.hpp, validation/coverage.hpp):
// every feature's predicate on hand-built cases, true and false; which checks judge a feature of
// an engine (the model against exact, bullet, mujoco or a stated figure, bullet and mujoco against
// the model and the truth too, judged) and which do not (converged for the model, baseline,
// bullet_native, SKIPPED, UNPREDICTABLE); the features that do not apply to an engine; the reasons
// of an unjudged feature; and that uniting the coverage of two halves gives the coverage of the whole.
#include "validation/coverage.hpp"

#include "core/integrator_names.hpp"
#include "model/forces.hpp"
#include "model/integrators/symplectic_euler.hpp"
#include "validation/coverage_features.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

namespace tramp {
namespace {

// The seed case: the seed net, the seed ball over its centre, symplectic_euler on one thread, run
// by the model, the dynamic judges and exact.
CaseSpec seed_case(const std::string& name = "seed") {
    CaseSpec c;
    c.name = name;
    c.scene.trampolines.push_back(TrampolineSpec{});
    c.scene.ball = BallSpec{};
    c.engines = {"model", "bullet", "mujoco", "exact"};
    return c;
}

// The seed case changed; named at construction (assigning a name to a string member trips GCC 12's
// false -Wrestrict).
CaseSpec changed(const std::function<void(CaseSpec&)>& change, const std::string& name = "seed") {
    CaseSpec c = seed_case(name);
    change(c);
    return c;
}

bool has(const CaseSpec& c, const std::string& feature) {
    const auto names = features_of(c);
    return std::find(names.begin(), names.end(), feature) != names.end();
}

// The smallest n whose n × n net has at least `nodes` nodes.
int side_for(int nodes) { return static_cast<int>(std::ceil(std::sqrt(static_cast<double>(nodes)))); }

TEST(CoverageFeatures, TheFeaturesInTheirDocumentedOrder) {
    std::vector<std::string> expected = {"n_not_7",
                                         "spacing",
                                         "node_mass",
                                         "stiffness",
                                         "damping_zero",
                                         "rest_length_dynamic",
                                         "tilt",
                                         "translation",
                                         "several_nets",
                                         "ball_start_velocity",
                                         "release_time",
                                         "ball_mass",
                                         "ball_radius",
                                         "ball_over_no_net",
                                         "ball_through_a_cell",
                                         "gravity",
                                         "contact_stiffness"};
    for (const auto name : kIntegratorNames) expected.push_back("integrator_" + std::string(name));
    expected.push_back("fast_path");
    expected.push_back("two_threads");
    std::vector<std::string> names;
    for (const auto& f : scene_features()) names.push_back(f.name);
    EXPECT_EQ(names, expected);
}

TEST(CoverageFeatures, TheSeedCaseHasOnlyItsIntegrator) {
    EXPECT_EQ(features_of(seed_case()), std::vector<std::string>{"integrator_symplectic_euler"});
}

// Each change of the seed case gives its feature, and that one alone (besides the integrator).
TEST(CoverageFeatures, EachChangeOfTheSeedGivesItsFeature) {
    const std::vector<std::pair<std::string, std::function<void(CaseSpec&)>>> changes = {
        {"n_not_7", [](CaseSpec& c) { c.scene.trampolines[0].n = 9; }},
        {"spacing", [](CaseSpec& c) { c.scene.trampolines[0].spacing = 1.1; }},
        {"node_mass", [](CaseSpec& c) { c.scene.trampolines[0].node_mass = 0.2; }},
        {"stiffness", [](CaseSpec& c) { c.scene.trampolines[0].stiffness = 501; }},
        {"damping_zero", [](CaseSpec& c) { c.scene.trampolines[0].damping = 0; }},
        {"rest_length_dynamic", [](CaseSpec& c) { c.scene.trampolines[0].rest_length = 0.5; }},
        {"tilt", [](CaseSpec& c) { c.scene.trampolines[0].theta_x = 0.1; }},
        {"translation", [](CaseSpec& c) { c.scene.trampolines[0].translation.y() = 0.3; }},
        {"ball_start_velocity", [](CaseSpec& c) { c.scene.ball->velocity.y() = -0.5; }},
        {"release_time", [](CaseSpec& c) { c.scene.ball->release_time = 0.2; }},
        {"ball_mass", [](CaseSpec& c) { c.scene.ball->mass = 1.5; }},
        {"ball_radius", [](CaseSpec& c) { c.scene.ball->radius = 2.5; }},  // too big for a cell
        {"gravity", [](CaseSpec& c) { c.scene.gravity = 9.81; }},
        {"contact_stiffness", [](CaseSpec& c) { c.scene.ball->contact_stiffness = 2e5; }},
    };
    for (const auto& [feature, change] : changes) {
        SCOPED_TRACE(feature);
        EXPECT_EQ(features_of(changed(change)), (std::vector<std::string>{feature, "integrator_symplectic_euler"}));
    }
}

TEST(CoverageFeatures, SeveralNets) {
    CaseSpec two = seed_case();
    two.scene.trampolines.push_back(two.scene.trampolines[0]);
    two.scene.trampolines[1].translation = Vec3(0, 10, -3);
    EXPECT_TRUE(has(two, "several_nets"));
    EXPECT_FALSE(has(seed_case(), "several_nets"));
}

// A ball's features need a ball: without one, none of them.
TEST(CoverageFeatures, WithoutABallNoBallFeature) {
    CaseSpec rest = changed([](CaseSpec& c) { c.scene.trampolines[0].rest_length = 0.5; });
    rest.scene.ball.reset();
    EXPECT_FALSE(has(rest, "rest_length_dynamic")) << "a rest length in a static case";
    EXPECT_EQ(features_of(rest), std::vector<std::string>{"integrator_symplectic_euler"});
}

// Over no net: the start centre beyond the footprint grown by the radius (the seed net's half
// width is 3 m, the ball's radius 2 m), in the net's own frame.
TEST(CoverageFeatures, BallOverNoNetIsOutsideEveryFootprintGrownByTheRadius) {
    EXPECT_TRUE(has(changed([](CaseSpec& c) { c.scene.ball->position.x() = 5.01; }), "ball_over_no_net"));
    EXPECT_TRUE(has(changed([](CaseSpec& c) { c.scene.ball->position.y() = -5.01; }), "ball_over_no_net"));
    EXPECT_FALSE(has(changed([](CaseSpec& c) { c.scene.ball->position.x() = 4.99; }), "ball_over_no_net"))
        << "it grazes the rim";
    EXPECT_FALSE(has(seed_case(), "ball_over_no_net"));
    // Over the second of two nets: over a net.
    CaseSpec two = changed([](CaseSpec& c) { c.scene.ball->position.y() = 10; });
    EXPECT_TRUE(has(two, "ball_over_no_net"));
    two.scene.trampolines.push_back(two.scene.trampolines[0]);
    two.scene.trampolines[1].translation = Vec3(0, 10, -3);
    EXPECT_FALSE(has(two, "ball_over_no_net"));
    // A net tilted by a right angle stands in the x–z plane: a ball 7 m above its centre is 7 m
    // along its local v, outside; one 2 m above is inside.
    CaseSpec upright = changed([](CaseSpec& c) { c.scene.trampolines[0].theta_x = M_PI / 2; });
    EXPECT_TRUE(has(upright, "ball_over_no_net"));
    upright.scene.ball->position.z() = 2;
    EXPECT_FALSE(has(upright, "ball_over_no_net"));
}

// Through a cell: over a net, radius at most spacing/√2 (0.7071 m on the seed net).
TEST(CoverageFeatures, BallThroughACellFitsBetweenACellsCornerNodes) {
    EXPECT_TRUE(has(changed([](CaseSpec& c) { c.scene.ball->radius = 0.7; }), "ball_through_a_cell"));
    EXPECT_FALSE(has(changed([](CaseSpec& c) { c.scene.ball->radius = 0.71; }), "ball_through_a_cell"));
    EXPECT_FALSE(has(seed_case(), "ball_through_a_cell"));
    const CaseSpec beside = changed([](CaseSpec& c) {
        c.scene.ball->radius = 0.7;
        c.scene.ball->position.x() = 3.8;  // beyond 3 + 0.7 m
    });
    EXPECT_FALSE(has(beside, "ball_through_a_cell")) << "a small ball beside the net passes no cell";
    EXPECT_TRUE(has(beside, "ball_over_no_net"));
}

TEST(CoverageFeatures, OneFeaturePerIntegrator) {
    for (const auto name : kIntegratorNames) {
        const CaseSpec c = changed([&](CaseSpec& s) { s.run.integrator = std::string(name); });
        std::vector<std::string> integrators;
        for (const auto& f : features_of(c))
            if (f.starts_with("integrator_")) integrators.push_back(f);
        EXPECT_EQ(integrators, std::vector<std::string>{"integrator_" + std::string(name)});
    }
}

// The fast path and the two-thread path by the model's own sizes, not copied numbers.
TEST(CoverageFeatures, FastPathAndTwoThreadsFollowTheModelsSizes) {
    const int sweep = side_for(SymplecticEuler::kRowSweepNodes);
    EXPECT_TRUE(has(changed([&](CaseSpec& c) { c.scene.trampolines[0].n = sweep; }), "fast_path"));
    EXPECT_FALSE(has(changed([&](CaseSpec& c) { c.scene.trampolines[0].n = sweep - 1; }), "fast_path"));
    EXPECT_FALSE(has(changed([&](CaseSpec& c) {
                         c.scene.trampolines[0].n = sweep;
                         c.run.integrator = "rk4";
                     }),
                     "fast_path"));
    const int threaded = side_for(kThreadedNodes);
    auto big = [&](int n, int threads) {
        return changed([&](CaseSpec& c) {
            c.scene.trampolines[0].n = n;
            c.run.threads = threads;
        });
    };
    EXPECT_TRUE(has(big(threaded, 2), "two_threads"));
    EXPECT_FALSE(has(big(threaded, 1), "two_threads"));
    EXPECT_FALSE(has(big(threaded - 1, 2), "two_threads")) << "a net below the threaded size runs on one";
}

// A scoped --set model:… changes what the model runs: its code paths follow it, the scene's
// features stay the case as written.
TEST(CoverageFeatures, TheModelsPathsAsTheModelRunsTheCase) {
    CaseSpec c = seed_case();
    EngineVariant model{"model", c.scene, c.run};
    model.scene.trampolines[0].n = side_for(kThreadedNodes);
    model.run.threads = 2;
    model.run.integrator = "rk4";
    c.variants.push_back(model);
    EXPECT_TRUE(has(c, "two_threads"));
    EXPECT_TRUE(has(c, "integrator_rk4"));
    EXPECT_FALSE(has(c, "integrator_symplectic_euler"));
    EXPECT_FALSE(has(c, "n_not_7")) << "the other engines run the net as written";
}

// ------------------------------------------------------------------------------------------------
// Judging

CheckResult outcome(const std::string& case_name, const std::string& reference, const std::string& candidate,
                    CheckStatus status = CheckStatus::pass, const std::string& reason = "") {
    CheckResult r;
    r.spec = CheckSpec{case_name, "apex_1", reference, candidate, 0.01, CheckKind::rel, 0, std::nullopt};
    r.status = status;
    r.reason = reason;
    return r;
}

CoverageRow row_of(const std::vector<CoverageRow>& rows, const std::string& feature,
                   const std::string& engine = "model") {
    for (const auto& r : rows)
        if (r.feature == feature && r.engine == engine) return r;
    throw std::out_of_range("no row " + engine + " " + feature);
}

// The model and each dynamic judge; not the static `exact`, not the study `bullet_native`.
TEST(Coverage, TheCoveredEnginesAreTheDynamicOnesThatAreNoStudy) {
    std::vector<std::string> names;
    for (const EngineTraits* e : covered_engines()) names.emplace_back(e->name);
    ASSERT_GE(names.size(), 3u);
    EXPECT_EQ(names.front(), "model");
    for (const char* judge : {"bullet", "mujoco"})
        EXPECT_NE(std::find(names.begin(), names.end(), judge), names.end()) << judge;
    for (const char* other : {"exact", "bullet_native"})
        EXPECT_EQ(std::find(names.begin(), names.end(), other), names.end()) << other;
}

TEST(Coverage, PerFeatureARowPerEngineInOrder) {
    const CaseSpec c = seed_case();
    const auto rows = coverage_rows({&c}, {});
    const auto engines = covered_engines();
    ASSERT_EQ(rows.size(), scene_features().size() * engines.size());
    for (std::size_t i = 0; i < rows.size(); ++i) {
        EXPECT_EQ(rows[i].feature, scene_features()[i / engines.size()].name);
        EXPECT_EQ(rows[i].engine, engines[i % engines.size()]->name);
    }
}

// An integrator an engine does not offer, and the model's own code paths, do not apply to it,
// whatever the cases: the row says so, and no case is listed.
TEST(Coverage, WhatAnEngineDoesNotRunDoesNotApplyToIt) {
    const CaseSpec c = changed([](CaseSpec& s) { s.run.integrator = "rk4"; });
    const auto rows = coverage_rows({&c}, {outcome("seed", "model", "bullet"), outcome("seed", "model", "mujoco")});
    for (const char* feature : {"integrator_rk4", "integrator_velocity_verlet", "fast_path", "two_threads"}) {
        const CoverageRow bullet = row_of(rows, feature, "bullet");
        EXPECT_FALSE(bullet.applies()) << feature;
        EXPECT_TRUE(bullet.cases.empty()) << feature;
    }
    EXPECT_FALSE(row_of(rows, "integrator_velocity_verlet", "mujoco").applies());
    EXPECT_FALSE(row_of(rows, "fast_path", "mujoco").applies());
    const CoverageRow rk4 = row_of(rows, "integrator_rk4", "mujoco");
    EXPECT_TRUE(rk4.applies()) << "MuJoCo has an RK4";
    EXPECT_EQ(rk4.judged_by, std::vector<std::string>{"seed/apex_1/model/mujoco"});
    EXPECT_TRUE(row_of(rows, "integrator_rk4").applies());
}

// Bullet and MuJoCo are judged by the model, the truth and each other; a check between the model
// and exact judges neither.
TEST(Coverage, TheJudgesAreJudgedByOtherLineages) {
    const CaseSpec c = changed([](CaseSpec& s) { s.scene.gravity = 9.81; });
    const std::vector<CheckResult> outcomes = {
        outcome("seed", "converged", "bullet"),
        outcome("seed", "bullet", "mujoco"),
        outcome("seed", "exact", "model"),
        outcome("seed", "bullet_native", "mujoco"),
    };
    const auto rows = coverage_rows({&c}, outcomes);
    EXPECT_EQ(row_of(rows, "gravity", "bullet").judged_by,
              (std::vector<std::string>{"seed/apex_1/bullet/mujoco", "seed/apex_1/converged/bullet"}));
    EXPECT_EQ(row_of(rows, "gravity", "mujoco").judged_by, std::vector<std::string>{"seed/apex_1/bullet/mujoco"});
    EXPECT_EQ(row_of(rows, "gravity").judged_by, std::vector<std::string>{"seed/apex_1/exact/model"});
}

TEST(Coverage, AnEngineThatDoesNotRunTheCaseSaysSo) {
    const CaseSpec c = changed([](CaseSpec& s) {
        s.engines = {"model", "exact"};
        s.scene.gravity = 9.81;
    });
    const auto rows = coverage_rows({&c}, {outcome("seed", "exact", "model")});
    EXPECT_EQ(row_of(rows, "gravity", "bullet").reasons, std::vector<std::string>{"bullet does not run its cases"});
    EXPECT_EQ(row_of(rows, "gravity", "bullet").cases, std::vector<std::string>{"seed"});
}

// The model against exact, bullet, mujoco or a stated figure, on either side, judges; a FAIL is a
// verdict too.
TEST(Coverage, IndependentChecksOfTheModelJudge) {
    const CaseSpec c = changed([](CaseSpec& s) { s.scene.gravity = 9.81; });
    const std::vector<CheckResult> outcomes = {
        outcome("seed", "exact", "model"),
        outcome("seed", "model", "bullet", CheckStatus::fail),
        outcome("seed", "mujoco", "model", CheckStatus::missing),
        outcome("seed", "1", "model"),
    };
    const CoverageRow row = row_of(coverage_rows({&c}, outcomes), "gravity");
    EXPECT_EQ(row.cases, std::vector<std::string>{"seed"});
    EXPECT_EQ(row.judged_by,
              (std::vector<std::string>{"seed/apex_1/1/model", "seed/apex_1/exact/model", "seed/apex_1/model/bullet",
                                        "seed/apex_1/mujoco/model"}));
    EXPECT_TRUE(row.reasons.empty());
}

TEST(Coverage, ConvergedBaselineAndBulletNativeDoNotJudge) {
    const CaseSpec c = changed([](CaseSpec& s) { s.scene.gravity = 9.81; });
    const std::vector<CheckResult> outcomes = {
        outcome("seed", "converged", "model"),
        outcome("seed", "baseline", "model"),
        outcome("seed", "bullet_native", "model"),
        outcome("seed", "exact", "bullet"),
    };
    const CoverageRow row = row_of(coverage_rows({&c}, outcomes), "gravity");
    EXPECT_EQ(row.cases, std::vector<std::string>{"seed"});
    EXPECT_TRUE(row.judged_by.empty());
    EXPECT_EQ(row.reasons,
              std::vector<std::string>{"only checks against baseline/bullet_native/converged/exact -> bullet"});
}

TEST(Coverage, SkippedAndUnpredictableChecksDoNotJudge) {
    const CaseSpec c = changed([](CaseSpec& s) { s.scene.gravity = 9.81; });
    const std::vector<CheckResult> outcomes = {
        outcome("seed", "mujoco", "model", CheckStatus::skipped, "too big for MuJoCo"),
        outcome("seed", "model", "bullet", CheckStatus::unpredictable, "chaos"),
        outcome("seed", "converged", "model"),
    };
    const CoverageRow row = row_of(coverage_rows({&c}, outcomes), "gravity");
    EXPECT_TRUE(row.judged_by.empty());
    EXPECT_EQ(row.reasons,
              (std::vector<std::string>{"its checks against bullet were UNPREDICTABLE: chaos",
                                        "its checks against mujoco were SKIPPED: too big for MuJoCo"}));
}

TEST(Coverage, ReasonsWhenNoCaseOrNoCheck) {
    const CaseSpec c = seed_case();
    const auto rows = coverage_rows({&c}, {});
    EXPECT_EQ(row_of(rows, "gravity").reasons, std::vector<std::string>{kNoCaseReason});
    EXPECT_TRUE(row_of(rows, "gravity").cases.empty());
    EXPECT_EQ(row_of(rows, "integrator_symplectic_euler").reasons,
              std::vector<std::string>{"no check of its cases ran"});
}

// A feature judged on one case is judged: the other case's reason goes.
TEST(Coverage, OneJudgedCaseJudgesTheFeature) {
    const CaseSpec a = seed_case("a"), b = seed_case("b");
    const auto rows = coverage_rows({&a, &b}, {outcome("a", "converged", "model"), outcome("b", "exact", "model")});
    const CoverageRow row = row_of(rows, "integrator_symplectic_euler");
    EXPECT_EQ(row.cases, (std::vector<std::string>{"a", "b"}));
    EXPECT_EQ(row.judged_by, std::vector<std::string>{"b/apex_1/exact/model"});
    EXPECT_TRUE(row.reasons.empty());
}

// What `tramp merge` relies on: the coverage of two disjoint halves, united, is the whole's.
TEST(Coverage, UnitingTwoHalvesGivesTheWhole) {
    std::vector<CaseSpec> specs = {
        changed([](CaseSpec& s) { s.scene.gravity = 9.81; }, "a"),
        changed([](CaseSpec& s) { s.scene.gravity = 9.81, s.scene.ball->radius = 0.7; }, "b"),
        changed([](CaseSpec& s) { s.run.integrator = "rk4"; }, "c"),
        changed([](CaseSpec& s) { s.scene.ball->release_time = 0.5; }, "d"),
    };
    const std::vector<CheckResult> outcomes = {
        outcome("a", "converged", "model"),
        outcome("b", "mujoco", "model", CheckStatus::skipped, "refused"),
        outcome("c", "exact", "model"),
        outcome("d", "baseline", "model"),
    };
    std::vector<const CaseSpec*> all, first, second;
    for (std::size_t i = 0; i < specs.size(); ++i) {
        all.push_back(&specs[i]);
        (i % 2 ? second : first).push_back(&specs[i]);
    }
    const auto whole = coverage_rows(all, outcomes);
    const auto halves = united(coverage_rows(first, outcomes), coverage_rows(second, outcomes));
    ASSERT_EQ(halves.size(), whole.size());
    for (std::size_t i = 0; i < whole.size(); ++i) {
        SCOPED_TRACE(whole[i].engine + " " + whole[i].feature);
        EXPECT_EQ(halves[i].engine, whole[i].engine);
        EXPECT_EQ(halves[i].feature, whole[i].feature);
        EXPECT_EQ(halves[i].cases, whole[i].cases);
        EXPECT_EQ(halves[i].judged_by, whole[i].judged_by);
        EXPECT_EQ(halves[i].reasons, whole[i].reasons);
    }
    EXPECT_EQ(
        row_of(whole, "gravity").reasons,
        (std::vector<std::string>{"its checks against mujoco were SKIPPED: refused", "only checks against converged"}));
    EXPECT_EQ(row_of(whole, "integrator_rk4").judged_by, std::vector<std::string>{"c/apex_1/exact/model"});
}

}  // namespace
}  // namespace tramp
