#include "model/model_engine.hpp"
#include "core/observables.hpp"
#include "model/stability.hpp"
#include "tests/support/test_scenes.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace tramp {
namespace {

TEST(Stability, EstimateIsTheGershgorinBoundOfTheStiffestNode) {
    const Scene s = test::seed_scene(true);
    // (8·500 + 2·1e5) / 0.1 = 2.04e6 rad²/s².
    EXPECT_NEAR(estimate_stability(s).omega_max, std::sqrt(2.04e6), 1e-9);
    EXPECT_NEAR(estimate_stability(test::seed_scene(false)).omega_max, std::sqrt(4e4), 1e-12);
}

TEST(Stability, DtAboveTheEstimateIsRefusedWithTheEstimateAndADtThatWorks) {
    Scene s = test::seed_scene(true);
    s.ball->contact_stiffness = 1e6;
    const double limit = estimate_stability(s).dt_limit(2.0);
    try {
        ModelEngine engine(s, test::run_with_dt(1.01 * limit));
        FAIL() << "dt above the estimate was accepted";
    } catch (const std::invalid_argument& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("stability estimate"), std::string::npos) << message;
        EXPECT_NE(message.find("use dt <="), std::string::npos) << message;
        const double suggested = std::stod(message.substr(message.find("use dt <=") + 10));
        EXPECT_LE(suggested, 0.9 * limit);
        EXPECT_GT(suggested, 0.4 * limit);
    }
}

TEST(Stability, AStiffnessThatOverflowsTheEstimateSuggestsNoDt) {
    // 1e308 N/m times a node's four links overflows ω_max² to infinity: the estimate is 0 s, and
    // the refusal must not suggest "dt <= 0".
    Scene s = test::seed_scene(false);
    s.trampolines[0].stiffness = 1e308;
    try {
        ModelEngine engine(s, test::run_with_dt(1e-3));
        FAIL() << "an infinite omega_max was accepted";
    } catch (const std::invalid_argument& e) {
        const std::string message = e.what();
        EXPECT_EQ(message.find("use dt <="), std::string::npos) << message;
        EXPECT_NE(message.find("no dt > 0 is stable"), std::string::npos) << message;
        EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
}

TEST(Stability, DtSafelyBelowTheEstimateRunsWithBoundedEnergy) {
    Scene s = test::seed_scene(true);
    s.ball->contact_stiffness = 1e6;
    const double dt = 0.9 * estimate_stability(s).dt_limit(2.0);
    ModelEngine engine(s, test::run_with_dt(dt));
    const double e0 = energy(s, engine.state()).total();
    for (long k = 0; k * dt < 3.0; ++k) engine.step();
    // Damped scene: the energy may wobble by O(ω·dt) of the vibration energy, never grow.
    EXPECT_LT(energy(s, engine.state()).total(), e0 * (1 + 1e-3));
}

TEST(Stability, ABlowUpStopsWithTimeNodeAndLikelyCause) {
    Scene s = test::seed_scene(false);
    RunSettings run = test::run_with_dt(3.0 * estimate_stability(s).dt_limit(2.0));
    run.enforce_stability_estimate = false;  // let it run to see the guard catch it
    ModelEngine engine(s, run);
    try {
        for (int k = 0; k < 100000; ++k) engine.step();
        FAIL() << "an unstable run was not stopped";
    } catch (const SimulationError& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("at t = "), std::string::npos) << message;
        EXPECT_NE(message.find("node "), std::string::npos) << message;
        EXPECT_NE(message.find("likely cause"), std::string::npos) << message;
    }
}

TEST(Stability, NonPositiveDtIsRefused) {
    EXPECT_THROW(ModelEngine(test::seed_scene(false), test::run_with_dt(0.0)), std::invalid_argument);
    EXPECT_THROW(ModelEngine(test::seed_scene(false), test::run_with_dt(-1e-3)), std::invalid_argument);
}

}  // namespace
}  // namespace tramp
