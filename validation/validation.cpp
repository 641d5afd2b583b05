#include "validation/validation.hpp"

#include "core/input_error.hpp"
#include "runs/output_budget.hpp"
#include "runs/run_info.hpp"
#include "tables/output_paths.hpp"
#include "validation/coverage.hpp"
#include "validation/diagnosis.hpp"
#include "validation/horizon.hpp"
#include "validation/independent_checks.hpp"
#include "validation/independent_static_checks.hpp"
#include "validation/junit.hpp"
#include "validation/random_scenes.hpp"
#include "validation/shared_runs.hpp"

#include <algorithm>
#include <chrono>
#include <string>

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
    v.totals = tally(v.outcomes);
    return v;
}

namespace {

// A failed job has no metrics: blessing it would erase its case's baseline.
std::string update_baseline(const std::filesystem::path& path, Baseline& baseline,
                            const std::vector<EngineResult>& results, const std::vector<CheckSpec>& checks,
                            const std::vector<CaseTruth>& truths) {
    if (const auto failed = unexpected_failures(results, checks); !failed.empty())
        return "not updating " + path.string() + ": " + std::to_string(failed.size()) +
            " job stage(s) failed (failures.csv)";
    bless(baseline, predictable_only(results, truths));  // never a metric past the horizon
    write_baseline(path, baseline);
    return "updated " + path.string() + " (" + std::to_string(baseline.size()) + " values)";
}

}  // namespace

std::vector<EngineResult> ValidationRun::judged() const {
    std::vector<EngineResult> all = results;
    for (const auto& t : truths) all.push_back(converged_result(t));
    return all;
}

ValidationRun run_validation_jobs(const ValidationOptions& o, const std::filesystem::path& cases_dir,
                                  Progress* progress) {
    ValidationRun run;
    for (const auto& text : o.overrides) run.overrides.push_back(parse_override(text));
    run.library = load_cases(cases_dir, run.overrides);
    // The twins against `independent` are made by rule, not read (docs/metrics.md#the-independent-truth).
    run.checks = load_checks(cases_dir / "checks.csv", run.library);
    run.checks = by_rule_in_case_order(run.checks, independent_twins(run.checks, run.library), run.library);
    run.checks = by_rule_in_case_order(run.checks, independent_static_twins(run.checks, run.library), run.library);
    run.baseline = load_baseline(cases_dir / "baseline.csv");
    run.slice = select_cases(run.library, run.checks, o.case_names, parse_shard(o.shard));

    prepare_output_folder(o.out);
    run.jobs = validation_jobs(run.slice, run.checks, o.update_baseline);
    require_room_for(o.out, estimated_output_bytes(run.jobs, 0), run.jobs.size());
    // ball.csv as the runs go; one run of `independent` per physics (validation/shared_runs.hpp)
    run.results = run_jobs_once_per_physics(run.jobs, o.jobs, {0, o.out}, progress);
    run.truths =
        case_truths(cases_needing_truth(run.slice, run.checks), output_path(o.out, {"converged"}), o.jobs, progress);
    std::vector<CheckSpec> agreement = truth_agreement_checks(run.truths, run.results);
    for (CheckSpec& c : exact_motion_agreement_checks(run.results)) agreement.push_back(std::move(c));
    for (CheckSpec& c : static_agreement_checks(run.results, run.library)) agreement.push_back(std::move(c));
    run.checks = by_rule_in_case_order(run.checks, agreement, run.library);
    return run;
}

void write_validation_tables(const std::filesystem::path& out, const std::string& command_line,
                             const std::filesystem::path& cases_dir, const ValidationRun& run,
                             const std::vector<EngineResult>& judged, const Verdict& verdict) {
    write_run_info(out, current_run_info(command_line, run.overrides), cases_dir);
    write_trajectories(out, run.results);
    write_metrics(output_path(out, {"metrics.csv"}), metric_rows(judged));
    write_truth(output_path(out, {"truth.csv"}), with_independent_values(truth_rows(run.truths), run.results));
    write_failures(output_path(out, {"failures.csv"}), verdict.failures);
    const std::vector<CheckRow> checks = check_rows(verdict.outcomes);
    write_check_rows(output_path(out, {"checks.csv"}), checks);
    write_coverage(output_path(out, {"coverage.csv"}), coverage_rows(run.slice, verdict.outcomes));
    write_junit(out, checks, verdict.failures);  // from the rows just written, as `tramp merge` does
}

Verdict run_validation(const ValidationOptions& o, Progress* progress) {
    parse_shard(o.shard);
    std::filesystem::path cases_dir = o.cases_dir;
    RandomValidation random;
    if (o.random > 0) {  // scenes nobody tuned, written as ordinary tables into OUT/random and validated
        if (!o.case_names.empty() || !o.overrides.empty() || o.update_baseline)
            throw InputError(
                "--random takes no --case, --set or --update-baseline (rerun a drawn case with --cases OUT/random)");
        prepare_output_folder(o.out);
        random = write_random_tables(o.out, {o.random, o.seed, o.jobs, progress});
        cases_dir = random.folder;
    }
    ValidationRun run = run_validation_jobs(o, cases_dir, progress);
    const std::vector<EngineResult> judged = run.judged();

    std::string baseline_message;
    if (o.update_baseline)
        baseline_message =
            update_baseline(cases_dir / "baseline.csv", run.baseline, run.results, run.checks, run.truths);
    Verdict verdict = judge(run.slice, run.checks, judged, run.baseline, run.truths);
    for (const auto& r : run.results)
        for (const auto& note : r.notes) verdict.notes.push_back(r.case_name + " " + r.engine + ": " + note);
    verdict.baseline_message = baseline_message;
    const auto diagnosis_start = std::chrono::steady_clock::now();
    Diagnosis diagnosis =
        diagnose({cases_dir, run.overrides, run.slice, &verdict.outcomes, &run.results, o.jobs, &run.truths});
    verdict.diagnosis_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - diagnosis_start).count();
    verdict.diagnosis = std::move(diagnosis.rows);
    verdict.diagnosis_runs = diagnosis.probe_runs;

    write_validation_tables(o.out, o.command_line, cases_dir, run, judged, verdict);
    write_diagnosis(output_path(o.out, {"diagnosis.csv"}), verdict.diagnosis);
    if (o.random > 0) verdict.random_summary = random_summary(verdict.outcomes, run.truths, o.seed, random.limits);
    return verdict;
}

}  // namespace tramp
