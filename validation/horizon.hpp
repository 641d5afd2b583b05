// What validation does with the predictable horizon (docs/metrics.md#checks): a check on a dynamic
// metric the converged truth cannot vouch for is UNPREDICTABLE — neither passed nor blessed.
#pragma once

#include "runs/runner.hpp"
#include "tables/check_table.hpp"
#include "truth/truth.hpp"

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

}  // namespace tramp
