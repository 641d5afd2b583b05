// `tramp validate` as a library, so the tests run the same rows the command does: which jobs the
// checks need (engines and stages), the shard of the cases, and the verdict — checks judged from
// the results, failed jobs kept as results (OUT/failures.csv) rather than stopping the run.
#pragma once

#include "suite/case_table.hpp"
#include "suite/checks.hpp"
#include "suite/runner.hpp"

#include <string>
#include <vector>

namespace tramp {

struct Shard {
    int index = 1, count = 1;   // 1 ≤ index ≤ count
};

// "K/N" with 1 ≤ K ≤ N, both whole decimal numbers (""  is 1/1); InputError naming --shard otherwise.
Shard parse_shard(const std::string& text);

// Every N-th case starting at the K-th, in the given order (1-based K).
std::vector<const CaseSpec*> shard_of(const std::vector<const CaseSpec*>& cases, const Shard& shard);

// The jobs the checks need on these cases: each engine a check reads, running the stages its
// checks need (every stage when `all_stages`, as blessing a baseline does).
std::vector<RunJob> validation_jobs(const std::vector<const CaseSpec*>& cases, const std::vector<CheckSpec>& checks,
                                    bool all_stages = false);

struct Verdict {
    std::vector<CheckResult> outcomes;   // the checks of the cases, in checks.csv order
    std::vector<FailureRow> failures;    // failed jobs; a refusal a check expects is left out
    int failed_checks = 0;
    bool passed() const { return failed_checks == 0 && failures.empty(); }
};

// The failures of `results` no check expects (a refusal a `refused` check reads is its result).
std::vector<FailureRow> unexpected_failures(const std::vector<EngineResult>& results, const std::vector<CheckSpec>& checks);

// Judges the checks of `cases` from `results`.
Verdict judge(const std::vector<const CaseSpec*>& cases, const std::vector<CheckSpec>& checks,
              const std::vector<EngineResult>& results, const Baseline& baseline);

}  // namespace tramp
