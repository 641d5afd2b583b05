// The error engine `independent` states, and its own error: both tolerances a hundredfold below
// the reported run's move no metric of the seed drop by more than 1e-9 of its value, and the error
// it states (its change from a run a hundredfold looser) bounds that move.
#include "independent/independent_run.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace tramp::independent {
namespace {

Scene seed_drop() {
    Scene scene;
    scene.trampolines = {TrampolineSpec{}};
    scene.ball = BallSpec{};  // 1 kg, radius 2 m, from z = 7 m onto the 7×7 seed net
    return scene;
}

const NamedValue* find(const std::vector<NamedValue>& metrics, const std::string& name) {
    for (const NamedValue& m : metrics)
        if (m.name == name) return &m;
    return nullptr;
}

TEST(IndependentError, AHundredfoldFinerRunMovesNoMetricByMoreThanTheStatedError) {
    const Scene scene = seed_drop();
    RunSettings settings;
    settings.duration = 3.0;
    const OwnObservation stated = observe(scene, settings);
    const SingleRun finer = run_once(scene, settings.duration, {1e-14, 1e-14});
    int compared = 0;
    for (const std::string name : {"apex_1", "contact_duration_1", "contact_duration_2"}) {
        const NamedValue* f = find(finer.metrics, name);
        ASSERT_NE(f, nullptr) << name;
        for (const OwnMeasure& m : stated.measures) {
            if (m.name != name) continue;
            const double moved = std::abs(m.value - f->value);
            EXPECT_LE(moved, 1e-9 * std::abs(m.value)) << name;
            EXPECT_LE(moved, m.error) << name << ": the stated error must bound the move";
            ++compared;
        }
    }
    EXPECT_EQ(compared, 3);
}

}  // namespace
}  // namespace tramp::independent
