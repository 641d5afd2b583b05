// What validation does with the horizon (validation/horizon.hpp): a check on an unpredictable metric
// is UNPREDICTABLE with its reason and never passes, metrics past the horizon are never blessed,
// and checks are counted as validation or regression.
#include "validation/horizon.hpp"

#include "tables/check_tally.hpp"
#include "validation/checks.hpp"

#include <gtest/gtest.h>

namespace tramp {
namespace {

std::vector<CaseTruth> truths() {
    CaseTruth t;
    t.case_name = "drop";
    TruthMetric apex_1, apex_2;
    apex_1.name = "apex_1", apex_1.value = 5.0, apex_1.predictable = true, apex_1.reason = "extrapolated";
    apex_2.name = "apex_2", apex_2.value = 2.0, apex_2.predictable = false, apex_2.reason = "the 1e-9 m nudge moves it";
    t.metrics = {apex_1, apex_2};
    return {t};
}

CheckSpec spec(const std::string& metric, const std::string& reference) {
    CheckSpec c;
    c.case_name = "drop";
    c.metric = metric;
    c.reference = reference;
    c.candidate = "model";
    c.tolerance = 1;  // so loose that every value present would pass
    c.kind = CheckKind::abs;
    return c;
}

std::vector<EngineResult> results() {
    EngineResult model;
    model.case_name = "drop";
    model.engine = "model";
    model.metrics = {{"apex_1", 5.1}, {"apex_2", 2.1}, {"apex_3", 1.0}, {"rest_sag", -0.005}};
    return {model, converged_result(truths().front())};
}

TEST(Horizon, ACheckOnAnUnpredictableMetricIsUnpredictableWithItsReason) {
    Baseline baseline = {{{"drop", "model", "apex_2"}, 2.1}};
    CheckResult r = evaluate_check(spec("apex_2", "baseline"), results(), baseline);
    EXPECT_TRUE(r.passed()) << "it would pass on its numbers";
    apply_horizon(r, truths());
    EXPECT_FALSE(r.passed());
    EXPECT_EQ(r.status, CheckStatus::unpredictable);
    EXPECT_EQ(r.reason, "the 1e-9 m nudge moves it");
    EXPECT_NE(format_check_line(r).find("UNPREDICTABLE  drop  apex_2"), std::string::npos) << format_check_line(r);
    EXPECT_NE(format_check_line(r).find("the 1e-9 m nudge moves it"), std::string::npos);
}

TEST(Horizon, AMetricNoConvergedRunProducedIsUnpredictable) {
    CheckResult r = evaluate_check(spec("apex_3", "baseline"), results(), {{{"drop", "model", "apex_3"}, 1.0}});
    apply_horizon(r, truths());
    EXPECT_EQ(r.status, CheckStatus::unpredictable);
    EXPECT_EQ(r.reason, "no apex_3 in any converged run");
}

TEST(Horizon, PredictableStaticAndUntruthedChecksAreJudgedAsBefore) {
    CheckResult predictable = evaluate_check(spec("apex_1", "converged"), results(), {});
    apply_horizon(predictable, truths());
    EXPECT_EQ(predictable.status, CheckStatus::pass);
    EXPECT_EQ(*predictable.reference_value, 5.0);
    CheckResult statics =
        evaluate_check(spec("rest_sag", "baseline"), results(), {{{"drop", "model", "rest_sag"}, -0.005}});
    apply_horizon(statics, truths());
    EXPECT_EQ(statics.status, CheckStatus::pass);
    CheckSpec elsewhere = spec("apex_2", "baseline");
    elsewhere.case_name = "no_truth";
    CheckResult other = evaluate_check(elsewhere, results(), {});
    apply_horizon(other, truths());
    EXPECT_EQ(other.status, CheckStatus::missing);
}

TEST(Horizon, UnpredictableMetricsAreNeverBlessed) {
    Baseline baseline;
    bless(baseline, predictable_only({results().front()}, truths()));
    EXPECT_TRUE(baseline.count({"drop", "model", "apex_1"}));
    EXPECT_TRUE(baseline.count({"drop", "model", "rest_sag"}));
    EXPECT_FALSE(baseline.count({"drop", "model", "apex_2"}));
    EXPECT_FALSE(baseline.count({"drop", "model", "apex_3"}));
}

TEST(Horizon, CasesNeedATruthForADynamicMetricOrAConvergedReference) {
    CaseSpec drop, statics, other;
    drop.name = "drop", statics.name = "statics", other.name = "other";
    CheckSpec on_statics = spec("rest_sag", "exact");
    on_statics.case_name = "statics";
    CheckSpec converged = spec("rest_sag", "converged");
    converged.case_name = "other";
    const auto needed =
        cases_needing_truth({&drop, &statics, &other}, {spec("apex_1", "baseline"), on_statics, converged});
    ASSERT_EQ(needed.size(), 2u);
    EXPECT_EQ(needed[0], &drop);
    EXPECT_EQ(needed[1], &other);
    EXPECT_TRUE(is_dynamic_metric("touch_12"));
    EXPECT_TRUE(is_dynamic_metric("passed_through"));
    EXPECT_FALSE(is_dynamic_metric("touch_"));
    EXPECT_FALSE(is_dynamic_metric("steps"));
}

TEST(Horizon, TotalsCountValidationAndRegressionApart) {
    std::vector<CheckResult> r(5);
    r[0].spec = spec("apex_1", "converged"), r[0].status = CheckStatus::pass;
    r[1].spec = spec("apex_1", "bullet"), r[1].status = CheckStatus::fail;
    r[2].spec = spec("apex_1", "baseline"), r[2].status = CheckStatus::pass;
    r[3].spec = spec("apex_2", "baseline"), r[3].status = CheckStatus::unpredictable;
    r[4].spec = spec("apex_1", "mujoco"), r[4].status = CheckStatus::skipped;
    const CheckTotals t = tally(r);
    EXPECT_EQ(format_totals(t),
              "validation: 1 passed, 1 failed, 1 skipped; regression: 1 passed, 0 failed, 1 unpredictable");
    EXPECT_FALSE(t.all_passed());
    EXPECT_TRUE(tally({r[0], r[4]}).all_passed()) << "a skipped check fails nothing";
    EXPECT_TRUE(tally({r[0], r[2]}).all_passed());
    EXPECT_FALSE(tally({r[0], r[3]}).all_passed()) << "an unpredictable check makes validation fail";
}

}  // namespace
}  // namespace tramp
