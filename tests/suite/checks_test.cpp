// How one check is judged (suite/checks.hpp): the edges of the comparison, and blessing.
#include "suite/checks.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace tramp {
namespace {

CheckSpec check(const std::string& kind, double tolerance) {
    // Built in one aggregate: member-wise string assignment trips GCC 12's -Wrestrict false positive.
    return CheckSpec{"a", "apex_1", "exact", "model", tolerance, kind};
}

std::vector<EngineResult> results(double reference, double candidate) {
    return {{"a", "exact", {{"apex_1", reference}}, {}, {}, {}}, {"a", "model", {{"apex_1", candidate}}, {}, {}, {}}};
}

TEST(EvaluateCheck, RelativeDifferenceIsOverTheReferenceMagnitude) {
    const CheckResult r = evaluate_check(check("rel", 0.01), results(-2.0, -2.03), {});
    EXPECT_NEAR(r.difference, 0.015, 1e-15);
    EXPECT_FALSE(r.pass);
    EXPECT_EQ(r.status, "FAIL");
}

TEST(EvaluateCheck, RelativeToAZeroReferenceOnlyAnEqualCandidatePasses) {
    const CheckResult equal = evaluate_check(check("rel", 1e-9), results(0.0, 0.0), {});
    EXPECT_TRUE(equal.pass);
    EXPECT_EQ(equal.difference, 0.0);
    const CheckResult tiny = evaluate_check(check("rel", 1e-9), results(0.0, 1e-300), {});
    EXPECT_FALSE(tiny.pass);
    EXPECT_TRUE(std::isinf(tiny.difference));
}

TEST(EvaluateCheck, NanNeverPasses) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_FALSE(evaluate_check(check("abs", 1e300), results(1.0, nan), {}).pass);
    EXPECT_FALSE(evaluate_check(check("abs", 1e300), results(nan, 1.0), {}).pass);
    EXPECT_FALSE(evaluate_check(check("rel", 1e300), results(nan, nan), {}).pass);
}

TEST(EvaluateCheck, AValueThatWasNotProducedIsMissingAndFails) {
    auto only_reference = results(1.0, 1.0);
    only_reference[1].metrics.clear();
    const CheckResult r = evaluate_check(check("abs", 1.0), only_reference, {});
    EXPECT_EQ(r.status, "MISSING");
    EXPECT_FALSE(r.pass);
    EXPECT_FALSE(r.candidate_value.has_value());
}

TEST(EvaluateCheck, BaselineReferenceIsTheBlessedValueOfTheCandidate) {
    CheckSpec c = check("abs", 1e-12);
    c.reference = "baseline";
    const Baseline blessed = {{{"a", "model", "apex_1"}, 5.0}};
    EXPECT_TRUE(evaluate_check(c, results(0.0, 5.0), blessed).pass);
    EXPECT_FALSE(evaluate_check(c, results(0.0, 5.0 + 1e-9), blessed).pass);
    EXPECT_EQ(evaluate_check(c, results(0.0, 5.0), {}).status, "MISSING");   // nothing blessed yet
}

TEST(Bless, ReplacesTheRunsMetricsDropsStaleOnesAndNeverAMachineCost) {
    Baseline baseline = {{{"a", "model", "apex_2"}, 1.0},     // no longer produced: dropped
                         {{"b", "model", "apex_1"}, 7.0}};    // another case: kept
    bless(baseline, {{"a", "model", {{"apex_1", 2.0}, {"cpu_seconds", 0.5}, {"observe_seconds", 0.2}}, {}, {}, {}}});
    EXPECT_EQ(baseline.size(), 2u);
    EXPECT_EQ(baseline.at({"a", "model", "apex_1"}), 2.0);
    EXPECT_EQ(baseline.at({"b", "model", "apex_1"}), 7.0);
    EXPECT_FALSE(baseline.count({"a", "model", "cpu_seconds"}));
    EXPECT_FALSE(baseline.count({"a", "model", "observe_seconds"}));
}

}  // namespace
}  // namespace tramp
