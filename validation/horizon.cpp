#include "validation/horizon.hpp"

#include <algorithm>

namespace tramp {

namespace {

const CaseTruth* truth_of(const std::vector<CaseTruth>& truths, const std::string& case_name) {
    for (const auto& t : truths)
        if (t.case_name == case_name) return &t;
    return nullptr;
}

}  // namespace

std::vector<const CaseSpec*> cases_needing_truth(const std::vector<const CaseSpec*>& slice,
                                                 const std::vector<CheckSpec>& checks) {
    std::vector<const CaseSpec*> needed;
    for (const CaseSpec* c : slice)
        for (const auto& check : checks)
            if (check.case_name == c->name && !check.stated &&
                (is_dynamic_metric(check.metric) || check.reference_source() == SourceId::converged)) {
                needed.push_back(c);
                break;
            }
    return needed;
}

std::optional<std::string> unpredictable_reason(const std::vector<CaseTruth>& truths, const std::string& case_name,
                                                const std::string& metric) {
    if (!is_dynamic_metric(metric)) return std::nullopt;
    const CaseTruth* truth = truth_of(truths, case_name);
    if (!truth) return std::nullopt;
    const TruthMetric* m = truth->find(metric);
    if (!m) return "no " + metric + " in any converged run";
    if (m->predictable) return std::nullopt;
    return m->reason;
}

void apply_horizon(CheckResult& result, const std::vector<CaseTruth>& truths) {
    if (result.spec.stated) return;  // a stated figure judges the engine at its own dt, not the truth
    const auto reason = unpredictable_reason(truths, result.spec.case_name, result.spec.metric);
    if (!reason) return;
    result.status = CheckStatus::unpredictable;
    result.reason = *reason;
}

std::vector<EngineResult> predictable_only(const std::vector<EngineResult>& results,
                                           const std::vector<CaseTruth>& truths) {
    std::vector<EngineResult> kept = results;
    for (auto& r : kept)
        r.metrics.erase(std::remove_if(r.metrics.begin(), r.metrics.end(),
                                       [&](const Metric& m) {
                                           return unpredictable_reason(truths, r.case_name, m.name).has_value();
                                       }),
                        r.metrics.end());
    return kept;
}

}  // namespace tramp
