// What validation does with the predictable horizon (issue 13, docs/metrics.md#checks): a check
// on a dynamic metric the converged truth cannot vouch for is UNPREDICTABLE — neither passed nor
// blessed — and checks are counted in two kinds, validation (against exact, converged or another
// engine) and regression (against baseline).
#pragma once

#include "suite/checks.hpp"
#include "suite/truth.hpp"

#include <optional>
#include <string>
#include <vector>

namespace tramp {

// The cases of `slice` that need a truth: those with a check on a dynamic metric
// (is_dynamic_metric) or with `converged` as reference. A check against a stated figure (a hard
// case's energy bound, its passed_through, an expected refusal) judges the engine at its own dt,
// not against the truth: it needs none, and the horizon does not apply to it.
std::vector<const CaseSpec*> cases_needing_truth(const std::vector<const CaseSpec*>& slice,
                                                 const std::vector<CheckSpec>& checks);

// Why `metric` of `case_name` is not predictable, or nothing when it is, when it is not a
// dynamic metric, or when the case has no truth here. A dynamic metric the truth's runs never
// produced (apex_2 of a case whose truth bounces once) is not predictable either.
std::optional<std::string> unpredictable_reason(const std::vector<CaseTruth>& truths, const std::string& case_name,
                                                const std::string& metric);

// Marks `result` UNPREDICTABLE, with the reason, when its metric is not predictable.
void apply_horizon(CheckResult& result, const std::vector<CaseTruth>& truths);

// `results` without the metrics that are not predictable, for blessing: the baseline never
// guards chaos.
std::vector<EngineResult> predictable_only(const std::vector<EngineResult>& results,
                                           const std::vector<CaseTruth>& truths);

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
