// checks.csv and baseline.csv (docs/tables.md): what validation asserts, and the blessed metrics that
// guard model changes.
#pragma once

#include "suite/case_table.hpp"
#include "suite/check_status.hpp"
#include "suite/runner.hpp"

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

namespace tramp {

struct CheckSpec {
    std::string case_name;
    std::string metric;
    // exact, converged, bullet, bullet_native, mujoco, model, baseline, or a stated figure (a number)
    std::string reference;
    std::string candidate;  // the engine judged
    double tolerance = 0;
    CheckKind kind = CheckKind::abs;
    int line = 0;  // in checks.csv
    std::optional<double> stated;  // the figure, when `reference` is one
    // "seed_drop/rest_sag/exact/model": unique per row, usable as a test name.
    std::string id() const;
};

// Reads checks.csv; every case must be in `library` (when `library` holds all cases) and every
// field valid, else InputError with file, line and column.
std::vector<CheckSpec> load_checks(const std::filesystem::path& path, const CaseLibrary& library);

using BaselineKey = std::tuple<std::string, std::string, std::string>;  // case, engine, metric
using Baseline = std::map<BaselineKey, double>;

// A missing file is an empty baseline (nothing blessed yet); a malformed one is an InputError.
Baseline load_baseline(const std::filesystem::path& path);
void write_baseline(const std::filesystem::path& path, const Baseline& baseline);
// Every metric of `results` except the machine costs (is_machine_cost: cpu_seconds, observe_seconds).
void bless(Baseline& baseline, const std::vector<EngineResult>& results);

struct CheckResult {
    CheckSpec spec;
    std::optional<double> reference_value, candidate_value;
    // |candidate − reference|, divided by |reference| for kind rel; for kind max how far the
    // candidate is above the reference (0 below it).
    double difference = 0;
    CheckStatus status = CheckStatus::missing;
    // Why: for MISSING, why the value is not there (the job's failure, or a note); for
    // UNPREDICTABLE, why the truth cannot vouch for it; for SKIPPED, why the engine cannot run the case.
    std::string reason;
    bool passed() const { return status == CheckStatus::pass; }
};

// The engines a check reads: its reference (unless baseline, converged or a stated figure) and
// candidate.
std::vector<std::string> engines_of(const CheckSpec& check);

// Engines that must run for these checks on case `name` (not `baseline` or `converged`, which
// are no engines).
std::vector<std::string> engines_needed(const std::vector<CheckSpec>& checks, const std::string& name);
// The stages (runner.hpp) engine `engine` must run on case `name` for these checks.
Stages stages_needed(const std::vector<CheckSpec>& checks, const std::string& name, const std::string& engine);
// Whether a check expects this job's refusal (metric `refused` of that engine): the refusal is
// then the result the checks judge, not a failure.
bool refusal_expected(const std::vector<CheckSpec>& checks, const std::string& name, const std::string& engine);

CheckResult evaluate_check(const CheckSpec& check, const std::vector<EngineResult>& results, const Baseline& baseline);

void write_check_results(const std::filesystem::path& path, const std::vector<CheckResult>& results);
std::string format_check_line(const CheckResult& r);

// The jobs the checks need on these cases: each engine a check reads, running the stages its
// checks need (every stage when `all_stages`, as blessing a baseline does).
std::vector<RunJob> validation_jobs(const std::vector<const CaseSpec*>& cases, const std::vector<CheckSpec>& checks,
                                    bool all_stages = false);

// The failures of `results` no check expects (a refusal a `refused` check reads is its result).
std::vector<FailureRow> unexpected_failures(const std::vector<EngineResult>& results,
                                            const std::vector<CheckSpec>& checks);

}  // namespace tramp
