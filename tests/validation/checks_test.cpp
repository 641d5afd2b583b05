// Every row of cases/checks.csv on an ordinary case is its own test, so `ctest -L validation`
// names each check (the hard cases' rows run under `ctest -L stability`,
// tests/stability/hard_cases_test.cpp), judged as `tramp validate` judges it.
#include "tests/support/check_rows.hpp"

#include <gtest/gtest.h>

namespace tramp {
namespace {

class Check : public ::testing::TestWithParam<CheckSpec> {};

TEST_P(Check, Holds) {
    const CheckSpec& check = GetParam();
    const Verdict verdict = test::verdict_for(check.case_name);
    for (const auto& r : verdict.outcomes) {
        if (r.spec.id() == check.id()) {
            EXPECT_TRUE(r.pass) << format_check_line(r) << "\n  (cases/checks.csv line " << check.line << ")";
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Table, Check, ::testing::ValuesIn(test::check_rows(false)), test::check_test_name);

// validate fails a case whose job failed even when no check reads the failed stage.
class CaseJobs : public ::testing::TestWithParam<std::string> {};

TEST_P(CaseJobs, NoJobFails) {
    const Verdict verdict = test::verdict_for(GetParam());
    for (const auto& f : verdict.failures) ADD_FAILURE() << format_failure(f);
}

INSTANTIATE_TEST_SUITE_P(Table, CaseJobs, ::testing::ValuesIn(test::cases_of(test::check_rows(false))),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace tramp
