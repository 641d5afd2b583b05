// The two kinds of checks and how they are counted (docs/metrics.md#checks): a check against
// baseline guards regressions, every other one validates.
#pragma once

#include "tables/check_table.hpp"

#include <string>
#include <vector>

namespace tramp {

// A check against baseline guards regressions; every other one validates.
bool is_regression(const CheckSpec& check);

struct CheckTally {
    int passed = 0, failed = 0, unpredictable = 0, skipped = 0;  // failed: FAIL and MISSING
    void add(CheckStatus status);  // one check, counted by its status
};
struct CheckTotals {
    CheckTally validation, regression;
    bool all_passed() const;
    int passed() const { return validation.passed + regression.passed; }
    int failed() const { return validation.failed + regression.failed; }
};
CheckTotals tally(const std::vector<CheckResult>& results);
// "validation: 40 passed, 0 failed; regression: 52 passed, 0 failed", with ", U unpredictable"
// and ", S skipped" after a kind's counts when it has any.
std::string format_totals(const CheckTotals& totals);

}  // namespace tramp
