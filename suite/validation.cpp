#include "suite/validation.hpp"

#include "suite/horizon.hpp"

#include <algorithm>

namespace tramp {

Verdict judge(const std::vector<const CaseSpec*>& cases, const std::vector<CheckSpec>& checks,
              const std::vector<EngineResult>& results, const Baseline& baseline,
              const std::vector<CaseTruth>& truths) {
    Verdict v;
    for (const auto& check : checks) {
        const bool in_cases =
            std::any_of(cases.begin(), cases.end(), [&](const CaseSpec* c) { return c->name == check.case_name; });
        if (!in_cases) continue;
        v.outcomes.push_back(evaluate_check(check, results, baseline));
        apply_horizon(v.outcomes.back(), truths);
        v.failed_checks += fails_validation(v.outcomes.back().status);
    }
    v.failures = unexpected_failures(results, checks);
    return v;
}

}  // namespace tramp
