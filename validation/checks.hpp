// Judging checks (docs/metrics.md#checks): which engines and stages a check needs, a check's value
// against its reference, and blessing a baseline.
#pragma once

#include "runs/runner.hpp"
#include "tables/check_table.hpp"

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

namespace tramp {

// Every metric of `results` except the machine costs (is_machine_cost: cpu_seconds, observe_seconds).
void bless(Baseline& baseline, const std::vector<EngineResult>& results);

// The engines a check reads: its reference (unless baseline, converged or a stated figure) and
// candidate.
std::vector<std::string> engines_of(const CheckSpec& check);

// Engines that must run for these checks on case `name` (not `baseline` or `converged`, which
// are no engines).
std::vector<std::string> engines_needed(const std::vector<CheckSpec>& checks, const std::string& name);
// The stages (runner.hpp) that produce these metrics.
Stages stages_of_metrics(const std::vector<std::string>& metrics);
// The stages (runner.hpp) engine `engine` must run on case `name` for these checks.
Stages stages_needed(const std::vector<CheckSpec>& checks, const std::string& name, const std::string& engine);
// Whether a check expects this job's refusal (metric `refused` of that engine): the refusal is
// then the result the checks judge, not a failure.
bool refusal_expected(const std::vector<CheckSpec>& checks, const std::string& name, const std::string& engine);

CheckResult evaluate_check(const CheckSpec& check, const std::vector<EngineResult>& results, const Baseline& baseline);

// The jobs the checks need on these cases: each engine a check reads, running the stages its
// checks need (every stage when `all_stages`, as blessing a baseline does).
std::vector<RunJob> validation_jobs(const std::vector<const CaseSpec*>& cases, const std::vector<CheckSpec>& checks,
                                    bool all_stages = false);

// The failures of `results` no check expects (a refusal a `refused` check reads is its result).
std::vector<FailureRow> unexpected_failures(const std::vector<EngineResult>& results,
                                            const std::vector<CheckSpec>& checks);

}  // namespace tramp
