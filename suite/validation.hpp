// `tramp validate` as a library, so the tests run the same rows the command does: which jobs the
// checks need (engines and stages) and the verdict — checks judged from the results (the horizon
// applied), failed jobs kept as results (OUT/failures.csv) rather than stopping the run. Which
// cases a validation takes is suite/selection.hpp.
#pragma once

#include "suite/case_table.hpp"
#include "suite/checks.hpp"
#include "suite/runner.hpp"
#include "suite/truth.hpp"

#include <string>
#include <vector>

namespace tramp {

struct Verdict {
    std::vector<CheckResult> outcomes;  // the checks of the cases, in checks.csv order
    std::vector<FailureRow> failures;  // failed jobs; a refusal a check expects is left out
    int failed_checks = 0;  // not passed: FAIL, MISSING and UNPREDICTABLE
    bool passed() const { return failed_checks == 0 && failures.empty(); }
};

// Judges the checks of `cases` from `results` (engine `converged` among them when there are
// truths), a check on a metric past the horizon UNPREDICTABLE (suite/horizon.hpp).
Verdict judge(const std::vector<const CaseSpec*>& cases, const std::vector<CheckSpec>& checks,
              const std::vector<EngineResult>& results, const Baseline& baseline,
              const std::vector<CaseTruth>& truths = {});

}  // namespace tramp
