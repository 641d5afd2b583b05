// The checks validate makes by rule for engine `independent` (docs/metrics.md#the-independent-truth):
// the twin of each check against converged, and the agreement of the two truths with a tolerance
// made of both error estimates and the truth's resolution.
#include "validation/independent_checks.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace tramp {
namespace {

CaseSpec drop(const std::string& name, double duration) {
    CaseSpec c;
    c.name = name;
    c.scene.trampolines = {TrampolineSpec{}};
    c.scene.ball = BallSpec{};
    c.run.duration = duration;
    c.engines = {"model"};
    return c;
}

CheckSpec check(const std::string& case_name, const std::string& reference) {
    static int line = 2;  // a row of checks.csv has its line; a check made by rule has 0
    CheckSpec c;
    c.line = line++;
    c.case_name = case_name;
    c.metric = "apex_1";
    c.reference = reference;
    c.candidate = "model";
    c.tolerance = 2e-3;
    c.kind = CheckKind::rel;
    return c;
}

TEST(IndependentChecks, EveryCheckAgainstConvergedHasItsTwinWhereIndependentRuns) {
    CaseLibrary library;
    // 49 nodes × 3 s runs; 49 nodes × 100 s is past the cost rule.
    library.cases = {drop("short", 3), drop("long", 100)};
    const std::vector<CheckSpec> read = {check("short", "converged"), check("short", "bullet"),
                                         check("long", "converged")};
    const auto all = by_rule_in_case_order(read, independent_twins(read, library), library);
    ASSERT_EQ(all.size(), 4u) << "one twin: of the converged check of the case independent runs";
    for (std::size_t i = 0; i < read.size(); ++i) EXPECT_EQ(all[i].id(), read[i].id()) << "the rows read stay first";
    const CheckSpec& twin = all.back();
    EXPECT_EQ(twin.case_name, "short");
    EXPECT_EQ(twin.reference, "independent");
    EXPECT_EQ(twin.candidate, "model");
    EXPECT_EQ(twin.tolerance, 2e-3);
    EXPECT_EQ(twin.kind, CheckKind::rel);
    EXPECT_EQ(twin.line, 0);
}

// A check against converged on a free net's probe has no twin: independent does not observe it.
TEST(IndependentChecks, NoTwinOnAMetricIndependentDoesNotObserve) {
    CaseLibrary library;
    library.cases = {drop("short", 3)};
    CheckSpec probe = check("short", "converged");
    probe.metric = "probe_w_1";
    EXPECT_TRUE(independent_twins({probe}, library).empty());
}

// kIndependentFamilies is what independent's run yields: on a drop every family of it and nothing
// else (its steps and CPU time aside), on a free net nothing outside it.
TEST(IndependentChecks, TheFamiliesIndependentObservesAreWhatItsRunYields) {
    CaseSpec vibrating = drop("vibrating", 0.05);
    vibrating.scene.ball.reset();
    vibrating.scene.trampolines[0].n = 6;
    std::vector<MetricFamilyId> seen;
    for (const CaseSpec& c : {drop("short", 3), vibrating}) {
        const EngineResult r = run_engine(c, "independent", {}, {false, false, true});  // its dynamic stage
        ASSERT_TRUE(r.failures.empty()) << c.name << ": " << r.failures.front().message;
        for (const auto& [name, value] : r.metrics) {
            const auto family = parse_metric(name)->id();
            if (family == MetricFamilyId::steps || family == MetricFamilyId::cpu_seconds) continue;
            EXPECT_NE(std::find(kIndependentFamilies.begin(), kIndependentFamilies.end(), family),
                      kIndependentFamilies.end())
                << c.name << ": " << name;
            seen.push_back(family);
        }
    }
    for (const MetricFamilyId f : kIndependentFamilies)
        EXPECT_NE(std::find(seen.begin(), seen.end(), f), seen.end()) << metric_family(f).name;
}

TEST(IndependentChecks, TheTwoTruthsAgreeWithinBothErrorsAndTheResolution) {
    CaseTruth truth;
    truth.case_name = "short";
    truth.h = 0x1p-13;
    TruthMetric apex{"apex_1", 5.0, 1e-8, 5.0, true, "extrapolated", 1.0, {}};
    TruthMetric duration{"contact_duration_1", 0.1, 1e-10, 5.0, true, "extrapolated", 1.0, {}};
    TruthMetric chaotic{"apex_2", 4.0, 1e-2, 1.0, false, "the nudge moves it", 2.0, {}};
    truth.metrics = {apex, duration, chaotic};
    EngineResult independent;
    independent.case_name = "short";
    independent.engine = "independent";
    independent.metrics = {{"apex_1", 5.0 + 3e-9}, {"contact_duration_1", 0.1}, {"apex_2", 4.1}};
    independent.metric_errors = {{"apex_1", 2e-9}, {"contact_duration_1", INFINITY}, {"apex_2", 1e-9}};
    const auto checks = truth_agreement_checks({truth}, {independent});
    ASSERT_EQ(checks.size(), 1u) << "only the predictable metric with a finite stated error";
    EXPECT_EQ(checks[0].reference, "converged");
    EXPECT_EQ(checks[0].candidate, "independent");
    EXPECT_EQ(checks[0].kind, CheckKind::abs);
    EXPECT_DOUBLE_EQ(checks[0].tolerance, 1e-8 + 2e-9 + kResolution * 5.0);
    const TruthMetric gain{"max_energy_gain", 0.0, 0.0, std::nullopt, true, "finest run", std::nullopt, {}};
    EXPECT_EQ(truth_resolution(truth, gain), kEnergyGainSpread) << "a maximum over the run, judged to its spread";
    const TruthMetric touch{"touch_1", 0.0, 0.0, std::nullopt, true, "same touches", 1.0, {}};
    EXPECT_EQ(truth_resolution(truth, touch), 0.0) << "a count is equal or not";
}

TEST(IndependentChecks, TruthCsvGetsTheIndependentValueAndItsError) {
    EngineResult independent;
    independent.case_name = "short";
    independent.engine = "independent";
    independent.metrics = {{"apex_1", 5.0}};
    independent.metric_errors = {{"apex_1", 2e-9}};
    TruthRow row;
    row.case_name = "short";
    row.metric = "apex_1";
    TruthRow other = row;
    other.metric = "apex_2";
    const auto rows = with_independent_values({row, other}, {independent});
    EXPECT_EQ(rows[0].independent, 5.0);
    EXPECT_EQ(rows[0].independent_error, 2e-9);
    EXPECT_FALSE(rows[1].independent.has_value());
}

}  // namespace
}  // namespace tramp
