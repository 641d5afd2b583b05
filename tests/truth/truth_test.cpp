// The converged truth (truth/truth_run.hpp, truth/truth.hpp): events land samples where the
// physics is not smooth, the ladder converges at rk4's order because of them, the seed drop's
// first bounce matches the independent converged value, the cache is keyed by the physics alone,
// and a chaotic case gets a horizon.
#include "truth/truth.hpp"

#include "runs/metrics.hpp"
#include "tests/support/test_folder.hpp"
#include "truth/truth_run.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace tramp {
namespace {

// The seed net and ball (docs/tables.md defaults) as a case.
CaseSpec seed_drop(double duration = 3.0) {
    CaseSpec c;
    c.name = "seed_drop";
    c.scene_name = "seed";
    c.scene.trampolines = {TrampolineSpec{}};
    c.scene.ball = BallSpec{};
    c.run.duration = duration;
    return c;
}

// A ball far above the seed net, never reaching it in `duration`: free flight only.
CaseSpec flight(double vz, double release_time, double duration) {
    CaseSpec c = seed_drop(duration);
    c.scene.ball->position = Vec3(0, 0, 100);
    c.scene.ball->velocity = Vec3(0, 0, vz);
    c.scene.ball->release_time = release_time;
    return c;
}

TEST(TruthRun, EndsExactlyAtTheDurationOnAGridOfH) {
    const Trajectory t = truth_run(flight(0, 0, 0.1), {0.03, Vec3::Zero()});
    ASSERT_EQ(t.size(), 5u);  // 0, 0.03, 0.06, 0.09, then 0.1 itself
    EXPECT_EQ(t.front().time, 0.0);
    EXPECT_EQ(t[2].time, 0.06);
    EXPECT_EQ(t.back().time, 0.1);
}

// rk4 integrates a constant acceleration exactly, so free flight is exact to round-off; the
// apex is a sample (the vertical velocity's sign change is an event), so the highest sample is
// the true apex, where a plain grid of h = 0.01 s would miss it by up to g·h²/8 = 1.2e-4 m.
TEST(TruthRun, TheApexIsASampleOfTheRun) {
    const double v = 3.3, g = 9.8;
    const Trajectory t = truth_run(flight(v, 0, 0.5), {0.01, Vec3::Zero()});
    double top = -INFINITY;
    for (const Sample& s : t) top = std::max(top, s.position.z());
    EXPECT_NEAR(top, 100 + v * v / (2 * g), 1e-10);
    const double end = 0.5;
    EXPECT_NEAR(t.back().position.z(), 100 + v * end - g * end * end / 2, 1e-10);
}

// The ball is held until release_time (not on the grid) and falls from exactly then.
TEST(TruthRun, TheReleaseIsSteppedOnto) {
    const double release = 0.0137, g = 9.8, end = 0.2;
    const Trajectory t = truth_run(flight(0, release, end), {0.01, Vec3::Zero()});
    const auto at_release = std::find_if(t.begin(), t.end(), [&](const Sample& s) { return s.time == release; });
    EXPECT_NE(at_release, t.end()) << "no sample at the release";
    EXPECT_NEAR(t.back().position.z(), 100 - g * (end - release) * (end - release) / 2, 1e-10);
}

// With the contact kinks stepped onto, apex_1 converges over h, h/2, h/4 at an order of at least
// 3 (plain rk4 across the kinks shows about 2, with scatter: truth/truth_run.hpp).
TEST(TruthRun, LocatedKinksConvergeAtHighOrder) {
    const CaseSpec c = seed_drop(2.2);  // past the first apex (about 1.92 s)
    const double h = 1.0 / 8192;
    std::vector<double> apex;
    for (double f : {1.0, 0.5, 0.25})
        apex.push_back(*find_metric(dynamic_metrics(truth_run(c, {h * f, Vec3::Zero()})), "apex_1"));
    const double order = std::log2(std::abs(apex[1] - apex[0]) / std::abs(apex[2] - apex[1]));
    EXPECT_GE(order, 3.0) << apex[0] << " " << apex[1] << " " << apex[2];
}

// The truth's target: apex_1 within 1e-4 relative of the independent converged value 5.08743
// (docs/engines.md, quoted to six digits, so ±5e-6), the difference covered by the error
// estimate and that rounding.
TEST(CaseTruth, SeedDropFirstBounceMatchesTheIndependentValue) {
    test::TempFolder cache;
    const CaseSpec c = seed_drop();
    const CaseTruth t = case_truths({&c}, cache.path(), 2).front();
    const TruthMetric* apex = t.find("apex_1");
    ASSERT_NE(apex, nullptr);
    EXPECT_TRUE(apex->predictable) << apex->reason;
    EXPECT_LT(std::abs(apex->value - 5.08743) / 5.08743, 1e-4);
    EXPECT_LE(std::abs(apex->value - 5.08743), apex->error_estimate + 5e-6);
    ASSERT_TRUE(apex->observed_order);
    EXPECT_GE(*apex->observed_order, kMinOrder);
    EXPECT_EQ(t.horizon, c.run.duration) << "every metric of the seed drop is predictable";
    // Engine converged carries the predictable metrics only.
    const EngineResult r = converged_result(t);
    EXPECT_EQ(r.engine, "converged");
    EXPECT_EQ(find_metric(r.metrics, "apex_1"), apex->value);
}

// The key is the physics: dt, integrator, engines and name do not change it; the ball's start
// does. A second call reads the cache and writes nothing.
TEST(CaseTruth, CachedByThePhysicsAlone) {
    CaseSpec a = seed_drop(1.5), b = a, moved = a;
    b.name = "other";
    b.run.dt = 1e-4;
    b.run.integrator = "contact_substep";
    b.engines = {"mujoco"};
    moved.scene.ball->position.z() += 1e-3;
    EXPECT_EQ(truth_fingerprint(a), truth_fingerprint(b));
    EXPECT_NE(truth_fingerprint(a), truth_fingerprint(moved));
    EXPECT_NE(truth_fingerprint(a).find("truth " + std::to_string(kTruthVersion) + ";"), std::string::npos);

    test::TempFolder cache;
    const auto first = case_truths({&a, &b}, cache.path(), 2);
    ASSERT_EQ(first.size(), 2u);
    EXPECT_EQ(first[1].case_name, "other");
    auto files = [&] {
        std::vector<std::pair<std::string, std::filesystem::file_time_type>> found;
        for (const auto& entry : std::filesystem::directory_iterator(cache.path()))
            found.emplace_back(entry.path().filename().string(), entry.last_write_time());
        std::sort(found.begin(), found.end());
        return found;
    };
    const auto before = files();
    EXPECT_EQ(before.size(), 3u) << "one truth for both cases: fields, metrics, heights";
    const auto again = case_truths({&a}, cache.path(), 1);
    EXPECT_EQ(files(), before);
    ASSERT_EQ(again.front().metrics.size(), first[0].metrics.size());
    for (std::size_t i = 0; i < first[0].metrics.size(); ++i) {
        EXPECT_EQ(again.front().metrics[i].name, first[0].metrics[i].name);
        EXPECT_EQ(again.front().metrics[i].value, first[0].metrics[i].value);
        EXPECT_EQ(again.front().metrics[i].predictable, first[0].metrics[i].predictable);
    }
    // A damaged cache is recomputed, not trusted.
    for (const auto& [name, time] : before)
        if (name.find("_metrics") != std::string::npos) test::write_text(cache.path() / name, "metric\ngarbage\n");
    EXPECT_EQ(case_truths({&a}, cache.path(), 1).front().metrics.size(), first[0].metrics.size());
}

// seed_four's ball touches trampolines 0, 1, 2; its third flight's apex moves by some 1e-5 m when
// the start moves by 1e-9 m, so the horizon is there and everything after it is unpredictable,
// passed_through included (a pass after the horizon cannot be ruled out).
TEST(CaseTruth, ChaosSetsTheHorizon) {
    CaseSpec c = seed_drop(6.5);  // the third flight rises from trampoline 2 (z = -15 m) to 4.1 m at about 5 s
    c.name = "four";
    c.scene.trampolines.clear();
    for (auto [theta, y, z] : {std::tuple{0.5, 6.0, 0.0}, {-0.5, -6.0, 4.0}, {-0.3, -6.0, -15.0}, {0.5, 6.0, -15.0}}) {
        TrampolineSpec t;
        t.theta_x = theta;
        t.translation = Vec3(0, y, z);
        c.scene.trampolines.push_back(t);
    }
    c.scene.ball->position = Vec3(0, 4.8, 7);
    test::TempFolder cache;
    const CaseTruth t = case_truths({&c}, cache.path(), 2).front();
    for (int k = 1; k <= 3; ++k) {
        const TruthMetric* touch = t.find("touch_" + std::to_string(k));
        ASSERT_NE(touch, nullptr);
        EXPECT_TRUE(touch->predictable) << touch->reason;
        EXPECT_EQ(touch->value, k - 1);
    }
    for (const char* name : {"apex_1", "apex_2", "contact_duration_1", "contact_duration_2"})
        EXPECT_TRUE(t.find(name) && t.find(name)->predictable) << name;
    const TruthMetric* apex_3 = t.find("apex_3");
    ASSERT_NE(apex_3, nullptr);
    EXPECT_FALSE(apex_3->predictable);
    EXPECT_NE(apex_3->reason.find("nudge"), std::string::npos) << apex_3->reason;
    ASSERT_TRUE(apex_3->phase_begin);
    EXPECT_EQ(t.horizon, *apex_3->phase_begin);
    for (const auto& m : t.metrics)
        if (m.phase_begin && *m.phase_begin >= t.horizon) {
            EXPECT_FALSE(m.predictable) << m.name;
        }
    ASSERT_NE(t.find("passed_through"), nullptr);
    EXPECT_FALSE(t.find("passed_through")->predictable);
    EXPECT_FALSE(find_metric(converged_result(t).metrics, "apex_3"));
}

}  // namespace
}  // namespace tramp
