// `tramp validate` as a library (docs/cli.md): the command parses its flags, calls run_validation
// and prints the Verdict; the validation tests call the same function. A job that fails — a
// blow-up, a relaxation that does not settle, an engine that throws or refuses its dt — is a
// result: the checks that needed it fail with its reason, and every other job still runs. Which
// cases a validation takes is validation/selection.hpp.
#pragma once

#include "core/input_error.hpp"
#include "runs/progress.hpp"
#include "runs/runner.hpp"
#include "tables/case_table.hpp"
#include "tables/check_tally.hpp"
#include "tables/diagnosis_table.hpp"
#include "truth/truth.hpp"
#include "validation/checks.hpp"
#include "validation/selection.hpp"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace tramp {

struct Verdict {
    std::vector<CheckResult> outcomes;  // the checks of the cases, in checks.csv order
    std::vector<FailureRow> failures;  // failed jobs; a refusal a check expects is left out
    int failed_checks = 0;  // not passed: FAIL, MISSING and UNPREDICTABLE
    CheckTotals totals;  // the outcomes counted by kind (tables/check_tally.hpp)
    // What run_validation has to say besides the checks, in the order it happened: the metrics
    // not defined for a case ("seed_rest model: …", for stderr), what became of the baseline, and
    // the closing note of a --random validation.
    std::vector<std::string> notes;
    std::string baseline_message;
    std::string random_summary;
    std::vector<DiagnosisRow> diagnosis;  // what broke, per case with a failed check (OUT/diagnosis.csv)
    // What finding it cost: its probe runs, and their wall time (s), a machine cost like cpu_seconds.
    int diagnosis_runs = 0;
    double diagnosis_seconds = 0;
    bool passed() const { return failed_checks == 0 && failures.empty(); }
    int exit_status() const { return passed() ? 0 : 1; }  // tramp validate's: 0 all passed, 1 not
};

struct ValidationOptions {
    std::filesystem::path cases_dir;  // scenes.csv, cases.csv, checks.csv, baseline.csv
    std::vector<std::string> case_names;  // empty: every case a check names
    std::vector<std::string> overrides;  // --set KEY=VALUE, as typed
    std::string shard;  // --shard K/N, empty for all
    int jobs = 1;
    std::filesystem::path out = "out";
    bool update_baseline = false;
    int random = 0;  // --random N: N scenes drawn by validation/random_scenes.hpp instead of the tables
    std::uint64_t seed = 1;
    std::string command_line;  // recorded in OUT/run_info.csv
};

// What a validation ran, before it is judged: tramp detect reruns one engine's jobs against the rest.
struct ValidationRun {
    std::vector<Override> overrides;  // --set, parsed
    CaseLibrary library;
    std::vector<CheckSpec> checks;
    Baseline baseline;
    std::vector<const CaseSpec*> slice;  // the cases validated, into `library`
    std::vector<RunJob> jobs;
    std::vector<EngineResult> results;  // of `jobs`, in their order
    std::vector<CaseTruth> truths;  // the converged truth of the cases that need it
    // The results and, as engine `converged`, the truths: what the checks judge.
    std::vector<EngineResult> judged() const;
};

// Loads the tables of `options` (with --set), runs the jobs the checks need and the converged
// truth (cached in OUT/converged). Throws InputError for bad input, before anything runs.
ValidationRun run_validation_jobs(const ValidationOptions& options, const std::filesystem::path& cases_dir,
                                  Progress* progress);

// What validate writes of a judged run: run_info.csv, the trajectories, metrics.csv (of `judged`,
// run.judged() as the checks read it), truth.csv, failures.csv, checks.csv and junit.xml.
void write_validation_tables(const std::filesystem::path& out, const std::string& command_line,
                             const std::filesystem::path& cases_dir, const ValidationRun& run,
                             const std::vector<EngineResult>& judged, const Verdict& verdict);

// Runs what the checks need (the jobs, then the converged truth, cached in OUT/converged), judges
// every check and writes OUT's tables (docs/cli.md, `tramp validate`). Throws InputError for bad
// input, before anything runs.
Verdict run_validation(const ValidationOptions& options, Progress* progress = nullptr);

// Judges the checks of `cases` from `results` (engine `converged` among them when there are
// truths), a check on a metric past the horizon UNPREDICTABLE (validation/horizon.hpp).
Verdict judge(const std::vector<const CaseSpec*>& cases, const std::vector<CheckSpec>& checks,
              const std::vector<EngineResult>& results, const Baseline& baseline,
              const std::vector<CaseTruth>& truths = {});

}  // namespace tramp
