// An engine that observes its own run (EngineRegistration::observe_dynamic, engine `independent`)
// reaches the results through its registration alone: the runner feeds none of its States to
// runs/metrics, so the shared observation cannot move its numbers.
#include "runs/engine_factory.hpp"
#include "runs/runner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

namespace tramp {
namespace {

CaseSpec seed_drop() {
    CaseSpec c;
    c.name = "seed_drop";
    c.scene.trampolines = {TrampolineSpec{}};
    c.scene.ball = BallSpec{};
    c.run.dt = 1e-3;
    c.run.duration = 3.0;
    c.engines = {"independent"};
    return c;
}

TEST(OwnObservation, TheRunnerFeedsNoSampleOfIndependentToTheSharedMetrics) {
    const auto out = std::filesystem::temp_directory_path() / "tramp_own_observation_test";
    std::filesystem::remove_all(out);
    const EngineResult r = run_engine(seed_drop(), "independent", RecordOptions{0, out});
    ASSERT_TRUE(r.failures.empty()) << r.failures.front().message;
    // A sample is a State handed to MetricsAccumulator (and ball.csv): none was.
    EXPECT_EQ(r.samples, 0);
    EXPECT_FALSE(std::filesystem::exists(out / "seed_drop" / "independent" / "ball.csv"));
    std::filesystem::remove_all(out);
    // Its contact durations are located instants, not the whole steps of dt the samples would give.
    const auto duration = find_metric(r.metrics, "contact_duration_1");
    ASSERT_TRUE(duration.has_value());
    const double steps = *duration / seed_drop().run.dt;
    EXPECT_GT(std::abs(steps - std::round(steps)), 1e-6);
    // Every physical metric comes with the error the engine states for it.
    for (const char* name : {"apex_1", "contact_duration_1", "touch_1", "max_energy_gain"})
        EXPECT_TRUE(find_metric(r.metric_errors, name).has_value()) << name;
}

// Its static stages reach the results through observe_static: its own metrics with their errors,
// and a note where the loaded problem is not defined (docs/metrics.md).
TEST(OwnObservation, IndependentReportsTheStaticMetricsItSolvedWithTheirErrors) {
    CaseSpec c = seed_drop();
    const EngineResult r = run_engine(c, "independent", {}, {true, true, false});
    ASSERT_TRUE(r.failures.empty()) << r.failures.front().message;
    EXPECT_EQ(r.samples, 0);
    for (const char* name : {"rest_sag", "loaded_sag", "ball_rest_z"}) {
        EXPECT_TRUE(find_metric(r.metrics, name).has_value()) << name;
        EXPECT_TRUE(find_metric(r.metric_errors, name).has_value()) << name;
    }
    EXPECT_FALSE(find_metric(r.metrics, "apex_1").has_value()) << "no dynamic stage was asked for";
    c.scene.ball->radius = 0.5;  // fits through the seed's 1 m cells
    const EngineResult through = run_engine(c, "independent", {}, {false, true, false});
    ASSERT_EQ(through.notes.size(), 1u);
    EXPECT_EQ(through.notes[0], "loaded_sag, ball_rest_z: not defined: the ball fits through a cell");
}

TEST(OwnObservation, ARunAboveItsCostRuleIsRefusedBeforeItRuns) {
    CaseSpec c = seed_drop();
    c.run.duration = 1000;  // 49 nodes × 1000 s
    const EngineResult r = run_engine(c, "independent");
    EXPECT_NE(r.unsupported.find("node-seconds"), std::string::npos) << r.unsupported;
    EXPECT_TRUE(r.metrics.empty());
}

}  // namespace
}  // namespace tramp
