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

// A check against converged on a metric independent does not observe (its step count) has no twin.
TEST(IndependentChecks, NoTwinOnAMetricIndependentDoesNotObserve) {
    CaseLibrary library;
    library.cases = {drop("short", 3)};
    CheckSpec steps = check("short", "converged");
    steps.metric = "steps";
    EXPECT_TRUE(independent_twins({steps}, library).empty());
}

// A linear free net (rest length 0, no dashpots) that modal_exact predicts: 6 × 6, rotated and
// raised so that its probe moves along a normal other than z, for 1/8 s sampled every 2^-10 s, so
// every instant k·duration/8 is a sample of modal_exact's.
CaseSpec free_net() {
    CaseSpec c = drop("free", 0.125);
    c.scene.ball.reset();
    TrampolineSpec& net = c.scene.trampolines[0];
    net.n = 6;
    net.damping = 0;
    net.rest_length = 0;
    net.theta_x = 0.3;
    net.translation = Vec3(0, 0, 1);
    c.run.dt = 0x1p-10;
    c.engines = {"modal_exact"};
    return c;
}

// Its twin of a check against modal_exact is against independent, with the same tolerance.
TEST(IndependentChecks, ACheckAgainstTheExactModesHasItsTwin) {
    CaseLibrary library;
    library.cases = {free_net()};
    CheckSpec probe = check("free", "modal_exact");
    probe.metric = "probe_w_3";
    probe.kind = CheckKind::abs;
    const auto twins = independent_twins({probe}, library);
    ASSERT_EQ(twins.size(), 1u);
    EXPECT_EQ(twins[0].reference, "independent");
    EXPECT_EQ(twins[0].candidate, "model");
    EXPECT_EQ(twins[0].metric, "probe_w_3");
    EXPECT_EQ(twins[0].tolerance, probe.tolerance);
    EXPECT_EQ(twins[0].line, 0);
}

// independent against modal_exact on each metric of the exact motion both measured: its stated
// error plus modal_exact's round-off (relative on the energy); not the maximum gain, and not a
// metric whose stated error is infinite.
TEST(IndependentChecks, IndependentAgreesWithTheExactModesWithinItsErrorAndTheirRoundOff) {
    EngineResult exact, independent;
    exact.case_name = independent.case_name = "free";
    exact.engine = "modal_exact";
    independent.engine = "independent";
    exact.metrics = {{"probe_w_1", -1e-3}, {"net_energy_end", -200.0}, {"max_energy_gain", 1e-15}, {"probe_w_2", 0}};
    independent.metrics = exact.metrics;
    independent.metric_errors = {
        {"probe_w_1", 3e-12}, {"net_energy_end", 1e-11}, {"max_energy_gain", 1e-15}, {"probe_w_2", INFINITY}};
    const auto checks = exact_motion_agreement_checks({exact, independent});
    ASSERT_EQ(checks.size(), 2u);
    EXPECT_EQ(checks[0].reference, "modal_exact");
    EXPECT_EQ(checks[0].candidate, "independent");
    EXPECT_EQ(checks[0].kind, CheckKind::abs);
    EXPECT_EQ(checks[0].metric, "probe_w_1");
    EXPECT_DOUBLE_EQ(checks[0].tolerance, 3e-12 + kModalExactLengthRoundOff);
    EXPECT_EQ(checks[1].metric, "net_energy_end");
    EXPECT_DOUBLE_EQ(checks[1].tolerance, 1e-11 + kModalExactEnergyRoundOff * 200.0);
    EXPECT_TRUE(exact_motion_agreement_checks({exact}).empty()) << "no check where independent did not run";
}

// independent's own observation of the probe (its located instants k·duration/8, the normal of
// the rotated net) and of the end energy matches the exact motion to the error it states.
TEST(IndependentChecks, IndependentObservesAFreeNetAsItsExactModesMove) {
    const CaseSpec c = free_net();
    const EngineResult independent = run_engine(c, "independent", {}, {});
    const EngineResult exact = run_engine(c, "modal_exact", {}, {});
    ASSERT_TRUE(independent.failures.empty()) << independent.failures.front().message;
    ASSERT_TRUE(exact.failures.empty()) << exact.failures.front().message;
    const auto checks = exact_motion_agreement_checks({exact, independent});
    ASSERT_EQ(checks.size(), 9u) << "probe_w_1 … probe_w_7, probe_w_end, net_energy_end";
    double moved = 0;  // m, the probe's largest excursion: it really moves
    for (const CheckSpec& check : checks) {
        const double i = *find_metric(independent.metrics, check.metric), e = *find_metric(exact.metrics, check.metric);
        EXPECT_LE(std::abs(i - e), check.tolerance) << check.metric << ": " << i << " against " << e;
        if (check.metric != "net_energy_end") moved = std::max(moved, std::abs(e));
    }
    // The static sag of this net is m·g/k times a few: 1e-3 m and more.
    EXPECT_GT(moved, 1e-4);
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
