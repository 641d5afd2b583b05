#include "suite/validation.hpp"

#include "suite/csv.hpp"

#include <algorithm>
#include <cctype>

namespace tramp {

Shard parse_shard(const std::string& text) {
    if (text.empty()) return {};
    auto whole = [](const std::string& part, int& value) {
        if (part.empty() || part.size() > 9 ||
            !std::all_of(part.begin(), part.end(), [](unsigned char c) { return std::isdigit(c); }))
            return false;
        value = std::stoi(part);
        return true;
    };
    const auto slash = text.find('/');
    Shard s;
    if (slash == std::string::npos || !whole(text.substr(0, slash), s.index) || !whole(text.substr(slash + 1), s.count) ||
        s.count < 1 || s.index < 1 || s.index > s.count)
        throw InputError("--shard " + csv::quoted_for_message(text) + ": expected K/N with 1 <= K <= N");
    return s;
}

std::vector<const CaseSpec*> shard_of(const std::vector<const CaseSpec*>& cases, const Shard& shard) {
    std::vector<const CaseSpec*> slice;
    for (std::size_t i = 0; i < cases.size(); ++i)
        if (static_cast<int>(i % shard.count) == shard.index - 1) slice.push_back(cases[i]);
    return slice;
}

std::vector<RunJob> validation_jobs(const std::vector<const CaseSpec*>& cases, const std::vector<CheckSpec>& checks,
                                    bool all_stages) {
    std::vector<RunJob> jobs;
    for (const CaseSpec* c : cases)
        for (const auto& engine : engines_needed(checks, c->name))
            jobs.push_back({c, engine, all_stages ? Stages{} : stages_needed(checks, c->name, engine)});
    return jobs;
}

Verdict judge(const std::vector<const CaseSpec*>& cases, const std::vector<CheckSpec>& checks,
              const std::vector<EngineResult>& results, const Baseline& baseline) {
    Verdict v;
    for (const auto& check : checks) {
        const bool in_cases = std::any_of(cases.begin(), cases.end(), [&](const CaseSpec* c) { return c->name == check.case_name; });
        if (!in_cases) continue;
        v.outcomes.push_back(evaluate_check(check, results, baseline));
        v.failed_checks += !v.outcomes.back().pass;
    }
    v.failures = unexpected_failures(results, checks);
    return v;
}

std::vector<FailureRow> unexpected_failures(const std::vector<EngineResult>& results, const std::vector<CheckSpec>& checks) {
    std::vector<FailureRow> rows;
    for (const auto& r : results) {
        const bool expected = r.refused && refusal_expected(checks, r.case_name, r.engine);
        for (const auto& f : r.failures)
            if (!(expected && f.stage == "start")) rows.push_back({r.case_name, r.engine, f.stage, f.time, f.message});
    }
    return rows;
}

}  // namespace tramp
