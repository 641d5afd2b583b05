// The hard cases of cases/cases.csv (tag hard): their rows of cases/checks.csv, judged as `tramp
// validate` judges them (energy bounded by a stated figure, passed_through, an expected refusal,
// contact staying local), and what no row can say: where their dt sits against the estimate, and
// the exact engine finding the slack net hanging, not as its unstable arch.
#include "model/integrators/integrator.hpp"
#include "tests/support/check_rows.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace tramp {
namespace {

class HardCaseCheck : public ::testing::TestWithParam<CheckSpec> {};

TEST_P(HardCaseCheck, Holds) {
    const CheckSpec& check = GetParam();
    ASSERT_TRUE(test::case_library().find(check.case_name).has_tag("hard"));
    const Verdict verdict = test::verdict_for(check.case_name);
    for (const auto& r : verdict.outcomes) {
        if (r.spec.id() == check.id()) {
            EXPECT_TRUE(r.passed()) << format_check_line(r) << "\n  (cases/checks.csv line " << check.line << ")";
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Table, HardCaseCheck, ::testing::ValuesIn(test::check_rows(true)), test::check_test_name);

// Every hard case has rows, and none of its jobs fails unless a row expects it (a refusal).
TEST(HardCases, EveryHardCaseHasChecksAndNoUnexpectedFailure) {
    const auto with_checks = test::cases_of(test::check_rows(true));
    for (const auto& c : test::case_library().cases) {
        if (!c.has_tag("hard")) continue;
        EXPECT_NE(std::find(with_checks.begin(), with_checks.end(), c.name), with_checks.end())
            << c.name << " has no row in cases/checks.csv";
        for (const auto& f : test::verdict_for(c.name).failures) ADD_FAILURE() << format_failure(f);
    }
}

TEST(HardCases, StiffContactSitsJustBelowTheEstimateAndItsRefusedTwinJustAbove) {
    for (const char* name : {"hard_stiff_1e6", "hard_stiff_1e7"}) {
        for (const std::string& which : {std::string(name), std::string(name) + "_refused"}) {
            const CaseSpec& c = test::case_library().find(which);
            const double ratio = c.run.dt / make_integrator(c.run.integrator)->dt_limit(c.scene, c.run.duration);
            if (which == name) {
                EXPECT_LT(ratio, 1.0) << which << " must run";
                EXPECT_GT(ratio, 0.95) << which << " must sit just below its estimate";
            } else {
                EXPECT_GT(ratio, 1.0) << which << " must be refused";
                EXPECT_LT(ratio, 1.05) << which << " must sit just above its estimate";
            }
        }
    }
}

// Error control keeps every hard case bounded: run with `--set integrator=adaptive` at the default
// tolerance, each one's rows against a stated figure (its energy gain's bound, passed_through,
// max_contacts) hold as validate judges them, with no failure (the engine's guard turns a blow-up
// into one). The `_refused` twins keep their fixed step, whose refusal the test above places.
// hard_fine is left out: its 40 401 nodes take 14 s of CPU under adaptive (measured,
// docs/integrators.md), the others about 0.3 s together.
TEST(HardCases, EveryOneButTheRefusedRunsBoundedUnderErrorControl) {
    for (CaseSpec c : test::case_library().cases) {
        const bool refused = c.name.size() > 8 && c.name.compare(c.name.size() - 8, 8, "_refused") == 0;
        if (!c.has_tag("hard") || refused || c.name == "hard_fine") continue;
        c.run.integrator = "adaptive";
        std::vector<CheckSpec> stated;
        for (const CheckSpec& row : test::check_rows(true))
            if (row.case_name == c.name && row.stated) stated.push_back(row);
        const std::vector<const CaseSpec*> cases = {&c};
        const Verdict verdict = judge(cases, stated, run_jobs(validation_jobs(cases, stated), 1), Baseline{});
        EXPECT_EQ(verdict.outcomes.size(), stated.size()) << c.name;
        for (const auto& r : verdict.outcomes) EXPECT_TRUE(r.passed()) << format_check_line(r);
        for (const auto& f : verdict.failures) ADD_FAILURE() << format_failure(f);
    }
}

// The slack net balances gravity both as an inverted arch above its frame (unstable) and hanging
// deep below it: exact finds the hanging one, by its continuation in the rest length, and the model
// settles there too (1e-6 relative: the precision of the model's relaxation, docs/metrics.md).
TEST(HardCaseSlack, ExactFindsTheHangingNetTheModelSettlesInNotTheArch) {
    const CaseSpec& c = test::case_library().find("hard_slack");
    const EngineResult exact = run_engine(c, "exact"), model = run_engine(c, "model", {}, Stages{true, true, false});
    for (const char* metric : {"rest_sag", "loaded_sag", "ball_rest_z"}) {
        const auto solved = find_metric(exact.metrics, metric), settled = find_metric(model.metrics, metric);
        ASSERT_TRUE(solved) << metric << ": " << (exact.failures.empty() ? "" : exact.failures.front().message);
        ASSERT_TRUE(settled) << metric;
        EXPECT_NEAR(*solved, *settled, 1e-6 * std::abs(*settled)) << metric;
    }
    EXPECT_LT(*find_metric(exact.metrics, "rest_sag"), 0.0);  // an arch has every node at or above its frame
}

}  // namespace
}  // namespace tramp
