#include "validation/coverage.hpp"

#include "tables/model_judge.hpp"
#include "validation/coverage_features.hpp"

#include <algorithm>
#include <set>

namespace tramp {

namespace {

std::vector<std::string> sorted_union(const std::vector<std::string>& a, const std::vector<std::string>& b) {
    std::set<std::string> all(a.begin(), a.end());
    all.insert(b.begin(), b.end());
    return {all.begin(), all.end()};
}

CoverageRow united_row(const CoverageRow& a, const CoverageRow& b) {
    CoverageRow row{a.feature, sorted_union(a.cases, b.cases), sorted_union(a.judged_by, b.judged_by), {}};
    if (!row.judged_by.empty()) return row;
    if (row.cases.empty()) {
        row.reasons = {kNoCaseReason};
        return row;
    }
    row.reasons = sorted_union(a.cases.empty() ? std::vector<std::string>{} : a.reasons,
                               b.cases.empty() ? std::vector<std::string>{} : b.reasons);
    return row;
}

// A judged check is a verdict on the model; SKIPPED and UNPREDICTABLE ones are verdicts on nothing.
bool judged(CheckStatus status) { return status != CheckStatus::skipped && status != CheckStatus::unpredictable; }

// The side of a check that is not the model, or both sides when neither is.
std::string counterpart(const CheckSpec& s) {
    if (s.candidate_engine() == EngineId::model) return s.reference;
    if (s.reference_source() == SourceId::model) return s.candidate;
    return s.reference + " -> " + s.candidate;
}

// What one case tells every feature it has: the checks that judge the model on it, or why none.
CoverageRow case_verdicts(const std::string& name, const std::vector<CheckResult>& outcomes) {
    CoverageRow row{"", {name}, {}, {}};
    std::set<std::string> others, unjudged;
    bool any = false;
    for (const auto& r : outcomes) {
        if (r.spec.case_name != name) continue;
        any = true;
        const auto judge = model_judge(r.spec.reference, r.spec.candidate);
        if (!judge)
            others.insert(counterpart(r.spec));
        else if (!judged(r.status))
            unjudged.insert("its checks against " + std::string(*judge) + " were " +
                            std::string(status_name(r.status)) + ": " + r.reason);
        else
            row.judged_by.push_back(r.spec.id());
    }
    if (!row.judged_by.empty()) return row;
    if (!any) {
        row.reasons = {"no check of its cases ran"};
    } else if (!unjudged.empty()) {
        row.reasons.assign(unjudged.begin(), unjudged.end());
    } else {
        std::string list;
        for (const auto& o : others) (list += list.empty() ? "" : "/") += o;
        row.reasons = {"only checks against " + list};
    }
    return row;
}

}  // namespace

std::vector<CoverageRow> united(const std::vector<CoverageRow>& a, const std::vector<CoverageRow>& b) {
    std::vector<CoverageRow> rows;
    auto find = [](const std::vector<CoverageRow>& in, const std::string& feature) -> const CoverageRow* {
        for (const auto& r : in)
            if (r.feature == feature) return &r;
        return nullptr;
    };
    const CoverageRow none{"", {}, {}, {kNoCaseReason}};
    for (const auto& r : a) {
        const CoverageRow* other = find(b, r.feature);
        rows.push_back(united_row(r, other ? *other : none));
    }
    for (const auto& r : b)
        if (!find(a, r.feature)) rows.push_back(united_row(r, none));
    return rows;
}

std::vector<CoverageRow> coverage_rows(const std::vector<const CaseSpec*>& cases,
                                       const std::vector<CheckResult>& outcomes) {
    std::vector<CoverageRow> rows;
    for (const auto& f : scene_features()) rows.push_back({f.name, {}, {}, {kNoCaseReason}});
    for (const CaseSpec* c : cases) {
        const CoverageRow verdicts = case_verdicts(c->name, outcomes);
        std::vector<CoverageRow> of_case;
        for (const auto& f : scene_features()) {
            of_case.push_back(f.has(*c) ? verdicts : CoverageRow{{}, {}, {}, {kNoCaseReason}});
            of_case.back().feature = f.name;
        }
        rows = united(rows, of_case);
    }
    return rows;
}

}  // namespace tramp
