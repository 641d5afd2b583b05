#include "validation/coverage.hpp"

#include "tables/engine_judge.hpp"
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
    // Whether a feature applies to an engine is the engine's, not the cases': either part says.
    if (!a.applies()) return a;
    if (!b.applies()) return b;
    CoverageRow row{a.engine, a.feature, sorted_union(a.cases, b.cases), sorted_union(a.judged_by, b.judged_by), {}};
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

// The side of a check that is not `engine`, or both sides when neither is.
std::string counterpart(const CheckSpec& s, const EngineTraits& engine) {
    if (s.candidate_engine() == engine.id) return s.reference;
    if (engine_id(s.reference) == engine.id) return s.candidate;
    return s.reference + " -> " + s.candidate;
}

// What one case tells every feature it has: the checks that judge `engine` on it, or why none.
CoverageRow case_verdicts(const std::string& name, const EngineTraits& engine,
                          const std::vector<CheckResult>& outcomes) {
    CoverageRow row{std::string(engine.name), "", {name}, {}, {}};
    std::set<std::string> others, unjudged;
    bool any = false;
    for (const auto& r : outcomes) {
        if (r.spec.case_name != name) continue;
        any = true;
        const auto judge = engine_judge(engine.name, r.spec.reference, r.spec.candidate);
        if (!judge)
            others.insert(counterpart(r.spec, engine));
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
    auto find = [](const std::vector<CoverageRow>& in, const CoverageRow& like) -> const CoverageRow* {
        for (const auto& r : in)
            if (r.feature == like.feature && r.engine == like.engine) return &r;
        return nullptr;
    };
    for (const auto& r : a) {
        const CoverageRow* other = find(b, r);
        rows.push_back(united_row(r, other ? *other : CoverageRow{r.engine, r.feature, {}, {}, {kNoCaseReason}}));
    }
    for (const auto& r : b)
        if (!find(a, r)) rows.push_back(united_row(r, CoverageRow{r.engine, r.feature, {}, {}, {kNoCaseReason}}));
    return rows;
}

namespace {

// The rows of one case: per feature and covered engine, its verdicts on that engine where the
// case has the feature as the engine runs it.
std::vector<CoverageRow> rows_of_case(const CaseSpec& c, const std::vector<CheckResult>& outcomes) {
    std::vector<CoverageRow> rows;
    std::vector<CoverageRow> verdicts;
    for (const EngineTraits* e : covered_engines())
        verdicts.push_back(lists_engine(c.engines, e->id)
                               ? case_verdicts(c.name, *e, outcomes)
                               : CoverageRow{{}, {}, {c.name}, {}, {std::string(e->name) + " does not run its cases"}});
    for (const auto& f : scene_features()) {
        std::size_t i = 0;
        for (const EngineTraits* e : covered_engines()) {
            const std::string why_not = f.reason_not_applicable(*e);
            CoverageRow row = !why_not.empty() ? CoverageRow{{}, {}, {}, {}, {why_not}}
                : f.has(c, *e)                 ? verdicts[i]
                                               : CoverageRow{{}, {}, {}, {}, {kNoCaseReason}};
            row.engine = e->name;
            row.feature = f.name;
            rows.push_back(std::move(row));
            ++i;
        }
    }
    return rows;
}

}  // namespace

std::vector<CoverageRow> coverage_rows(const std::vector<const CaseSpec*>& cases,
                                       const std::vector<CheckResult>& outcomes) {
    std::vector<CoverageRow> rows;
    for (const auto& f : scene_features())
        for (const EngineTraits* e : covered_engines()) {
            const std::string why_not = f.reason_not_applicable(*e);
            rows.push_back({std::string(e->name), f.name, {}, {}, {why_not.empty() ? kNoCaseReason : why_not}});
        }
    for (const CaseSpec* c : cases) rows = united(rows, rows_of_case(*c, outcomes));
    return rows;
}

}  // namespace tramp
