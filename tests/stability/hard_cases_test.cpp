// The hard cases of cases/cases.csv (tag hard), each with the behaviour its description promises:
// it runs with bounded energy, reports what it detected, or is refused before it starts.
#include "model/stability.hpp"
#include "model/integrator.hpp"
#include "suite/case_table.hpp"
#include "suite/runner.hpp"

#include <gtest/gtest.h>

namespace tramp {
namespace {

const std::filesystem::path kCases = std::filesystem::path(TRAMP_SOURCE_DIR) / "cases";

struct Expectation {
    std::string case_name;
    double passed_through;      // expected 0 or 1
    double max_energy_gain;     // upper bound, with where it comes from in the comment of the row
};

// Bounds: ~3× the measured max_energy_gain (symplectic Euler's O(dt) wobble at impact), so a
// change that doubles the scheme's error still passes and a blow-up (gain without bound) fails.
const std::vector<Expectation> kExpectations = {
    {"hard_heavy_10", 0, 1e-3},              // measured 1.9e-4: the net holds a 10 kg ball
    {"hard_heavy_100", 0, 1e-3},             // measured 0: the zero-rest-length net holds even 100 kg
    {"hard_stiff_1e6", 0, 2e-3},             // measured 4.1e-4 at dt just below the estimate
    {"hard_stiff_1e7", 0, 4e-3},             // measured 1.1e-3
    {"hard_fast", 0, 0.2},                   // measured 6.5%: the coarse contact at 50 m/s, reported
    {"hard_small_ball", 1, 1e-3},            // slips through a cell untouched: detected
    {"hard_boundary", 0, 2e-3},              // measured 3.6e-4
    {"hard_grazing", 0, 1e-3},               // measured 0: glances off the steep net
    {"hard_slack", 0, 1e-3},                 // measured 0: the slack net sags 1.7 m and holds
    {"hard_fine", 0, 1e-6},                  // measured 1.3e-9
    {"hard_release_oscillating", 0, 1e-3},   // measured 4.8e-5
};

class HardCase : public ::testing::TestWithParam<Expectation> {};

TEST_P(HardCase, BehavesAsItsDescriptionSays) {
    const Expectation& e = GetParam();
    const CaseLibrary library = load_cases(kCases, {}, {e.case_name});
    const CaseSpec& c = library.cases.front();
    ASSERT_TRUE(c.has_tag("hard"));
    preflight(c, "model");   // refused cases would throw here
    const EngineResult r = run_engine(c, "model");
    EXPECT_EQ(find_metric(r.metrics, "passed_through").value_or(-1), e.passed_through);
    const auto gain = find_metric(r.metrics, "max_energy_gain");
    ASSERT_TRUE(gain.has_value());
    EXPECT_LT(*gain, e.max_energy_gain);
}

INSTANTIATE_TEST_SUITE_P(Cases, HardCase, ::testing::ValuesIn(kExpectations),
                         [](const auto& info) { return info.param.case_name; });

TEST(HardCaseRefusal, StiffContactJustAboveTheEstimateIsRefusedBeforeItStarts) {
    for (const char* name : {"hard_stiff_1e6", "hard_stiff_1e7"}) {
        CaseSpec c = load_cases(kCases, {}, {name}).cases.front();
        const double limit = make_integrator(c.run.integrator)->dt_limit(c.scene);
        ASSERT_LT(c.run.dt, limit) << name << " must sit just below its estimate";
        EXPECT_GT(c.run.dt, 0.95 * limit) << name << " must sit just below its estimate";
        c.run.dt = 1.02 * limit;
        try {
            preflight(c, "model");
            FAIL() << name << " above the estimate was accepted";
        } catch (const InputError& error) {
            EXPECT_NE(std::string(error.what()).find("stability estimate"), std::string::npos) << error.what();
        }
    }
}

TEST(HardCaseLongRest, EnergyDriftIsReportedAndNeverAGainBeyondTheSchemeWobble) {
    const CaseSpec c = load_cases(kCases, {}, {"hard_long_rest"}).cases.front();
    const EngineResult model = run_engine(c, "model");
    // 60 s of the bare damped net: the plain energy's symplectic-Euler wobble (5e-8, measured;
    // see tests/model/energy_test.cpp) is all the "gain" there is; no drift builds up.
    EXPECT_LT(find_metric(model.metrics, "max_energy_gain").value(), 1e-7);
    const EngineResult exact = run_engine(c, "exact");
    EXPECT_NEAR(find_metric(model.metrics, "rest_sag").value(), find_metric(exact.metrics, "rest_sag").value(), 1e-8);
}

TEST(HardCaseSlack, NewtonRefusesTheUnstableArchAndSaysSo) {
    const CaseSpec c = load_cases(kCases, {}, {"hard_slack"}).cases.front();
    const EngineResult exact = run_engine(c, "exact");
    EXPECT_FALSE(find_metric(exact.metrics, "rest_sag").has_value());
    ASSERT_FALSE(exact.notes.empty());
    EXPECT_NE(exact.notes.front().find("unstable"), std::string::npos) << exact.notes.front();
}

}  // namespace
}  // namespace tramp
