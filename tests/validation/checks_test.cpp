// How one check is judged (validation/checks.hpp): the edges of the comparison, and blessing.
#include "validation/checks.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace tramp {
namespace {

CheckSpec check(CheckKind kind, double tolerance) {
    // Built in one aggregate: member-wise string assignment trips GCC 12's -Wrestrict false positive.
    return CheckSpec{"a", "apex_1", "exact", "model", tolerance, kind, 0, std::nullopt};
}

EngineResult result(const std::string& engine, Metrics metrics) {
    EngineResult r;
    r.case_name = std::string("a");  // a move: assigning the literal trips GCC 12's -Wrestrict false positive
    r.engine = engine;
    r.metrics = std::move(metrics);
    return r;
}

std::vector<EngineResult> results(double reference, double candidate) {
    return {result("exact", {{"apex_1", reference}}), result("model", {{"apex_1", candidate}})};
}

TEST(EvaluateCheck, RelativeDifferenceIsOverTheReferenceMagnitude) {
    const CheckResult r = evaluate_check(check(CheckKind::rel, 0.01), results(-2.0, -2.03), {});
    EXPECT_NEAR(r.difference, 0.015, 1e-15);
    EXPECT_FALSE(r.passed());
    EXPECT_EQ(r.status, CheckStatus::fail);
}

TEST(EvaluateCheck, RelativeToAZeroReferenceOnlyAnEqualCandidatePasses) {
    const CheckResult equal = evaluate_check(check(CheckKind::rel, 1e-9), results(0.0, 0.0), {});
    EXPECT_TRUE(equal.passed());
    EXPECT_EQ(equal.difference, 0.0);
    const CheckResult tiny = evaluate_check(check(CheckKind::rel, 1e-9), results(0.0, 1e-300), {});
    EXPECT_FALSE(tiny.passed());
    EXPECT_TRUE(std::isinf(tiny.difference));
}

TEST(EvaluateCheck, NanNeverPasses) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_FALSE(evaluate_check(check(CheckKind::abs, 1e300), results(1.0, nan), {}).passed());
    EXPECT_FALSE(evaluate_check(check(CheckKind::abs, 1e300), results(nan, 1.0), {}).passed());
    EXPECT_FALSE(evaluate_check(check(CheckKind::rel, 1e300), results(nan, nan), {}).passed());
}

TEST(EvaluateCheck, AValueThatWasNotProducedIsMissingAndFails) {
    auto only_reference = results(1.0, 1.0);
    only_reference[1].metrics.clear();
    const CheckResult r = evaluate_check(check(CheckKind::abs, 1.0), only_reference, {});
    EXPECT_EQ(r.status, CheckStatus::missing);
    EXPECT_FALSE(r.passed());
    EXPECT_FALSE(r.candidate_value.has_value());
}

// exact's stage failed (no stable equilibrium): a check against an engine that found one fails with
// exact's reason, and stays MISSING where the engine failed too.
TEST(EvaluateCheck, ExactFindingNoEquilibriumFailsTheCheckUnlessTheEngineFailedToo) {
    CheckSpec sag = check(CheckKind::abs, 1.0);
    sag.metric = "loaded_sag";
    auto r = results(1.0, 1.0);
    for (auto& job : r) job.metrics = {{"loaded_sag", -0.1}};
    r[0].metrics.clear();
    r[0].failures.push_back({Stage::loaded, 0.0, "no stable equilibrium found: the equilibrium found is unstable"});
    const CheckResult failed = evaluate_check(sag, r, {});
    EXPECT_EQ(failed.status, CheckStatus::fail);
    EXPECT_NE(failed.reason.find("exact loaded failed: no stable equilibrium found"), std::string::npos)
        << failed.reason;
    EXPECT_NE(format_check_line(failed).find("difference missing"), std::string::npos) << format_check_line(failed);
    std::swap(sag.reference, sag.candidate);  // exact as the candidate
    EXPECT_EQ(evaluate_check(sag, r, {}).status, CheckStatus::fail);
    r[1].metrics.clear();
    r[1].failures.push_back({Stage::loaded, 2.0, "the relaxation blew up"});
    EXPECT_EQ(evaluate_check(sag, r, {}).status, CheckStatus::missing);
    // exact's metric is missing for another reason (the problem is not defined): MISSING as before.
    r[0].failures.clear();
    r[1].metrics = {{"loaded_sag", -0.1}};
    r[1].failures.clear();
    EXPECT_EQ(evaluate_check(sag, r, {}).status, CheckStatus::missing);
}

// An engine that cannot represent the case (EngineResult::unsupported, from engine_refusal) judges
// nothing and fails nothing: a check that reads it, as candidate or as reference, is SKIPPED with
// the engine's own reason, even where the other value exists.
TEST(EvaluateCheck, AnEngineThatCannotRunTheCaseSkipsEveryCheckThatReadsIt) {
    for (const std::size_t refused : {std::size_t{0}, std::size_t{1}}) {
        auto r = results(1.0, 1.0);
        r[refused].metrics.clear();
        r[refused].unsupported = "too many bodies";
        const CheckResult c = evaluate_check(check(CheckKind::abs, 1.0), r, {});
        EXPECT_EQ(c.status, CheckStatus::skipped);
        EXPECT_EQ(c.reason, r[refused].engine + " cannot run this case: too many bodies");
        EXPECT_FALSE(c.passed());
        EXPECT_EQ(format_check_line(c).rfind("SKIPPED  a  apex_1  exact -> model", 0), 0u) << format_check_line(c);
    }
}

TEST(EvaluateCheck, BaselineReferenceIsTheBlessedValueOfTheCandidate) {
    CheckSpec c = check(CheckKind::abs, 1e-12);
    c.reference = "baseline";
    const Baseline blessed = {{{"a", "model", "apex_1"}, 5.0}};
    EXPECT_TRUE(evaluate_check(c, results(0.0, 5.0), blessed).passed());
    EXPECT_FALSE(evaluate_check(c, results(0.0, 5.0 + 1e-9), blessed).passed());
    EXPECT_EQ(evaluate_check(c, results(0.0, 5.0), {}).status, CheckStatus::missing);  // nothing blessed yet
}

TEST(Bless, ReplacesTheRunsMetricsDropsStaleOnesAndNeverAMachineCost) {
    Baseline baseline = {{{"a", "model", "apex_2"}, 1.0},  // no longer produced: dropped
                         {{"b", "model", "apex_1"}, 7.0}};  // another case: kept
    bless(baseline, {result("model", {{"apex_1", 2.0}, {"cpu_seconds", 0.5}, {"observe_seconds", 0.2}})});
    EXPECT_EQ(baseline.size(), 2u);
    EXPECT_EQ(baseline.at({"a", "model", "apex_1"}), 2.0);
    EXPECT_EQ(baseline.at({"b", "model", "apex_1"}), 7.0);
    EXPECT_FALSE(baseline.count({"a", "model", "cpu_seconds"}));
    EXPECT_FALSE(baseline.count({"a", "model", "observe_seconds"}));
}

}  // namespace
}  // namespace tramp
