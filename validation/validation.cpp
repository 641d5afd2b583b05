#include "validation/validation.hpp"

#include "runs/output_budget.hpp"
#include "runs/run_info.hpp"
#include "tables/output_paths.hpp"
#include "validation/horizon.hpp"
#include "validation/junit.hpp"
#include "validation/random_scenes.hpp"

#include <algorithm>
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

Verdict run_validation(const ValidationOptions& o, Progress* progress) {
    std::vector<Override> overrides;
    for (const auto& text : o.overrides) overrides.push_back(parse_override(text));
    const Shard shard = parse_shard(o.shard);
    std::filesystem::path cases_dir = o.cases_dir;
    RandomValidation random;
    if (o.random > 0) {  // scenes nobody tuned, written as ordinary tables into OUT/random and validated
        if (!o.case_names.empty() || !overrides.empty() || o.update_baseline)
            throw InputError(
                "--random takes no --case, --set or --update-baseline (rerun a drawn case with --cases OUT/random)");
        prepare_output_folder(o.out);
        random = write_random_tables(o.out, {o.random, o.seed, o.jobs, progress});
        cases_dir = random.folder;
    }
    const CaseLibrary library = load_cases(cases_dir, overrides);
    const std::vector<CheckSpec> checks = load_checks(cases_dir / "checks.csv", library);
    const std::filesystem::path baseline_path = cases_dir / "baseline.csv";
    Baseline baseline = load_baseline(baseline_path);
    const std::vector<const CaseSpec*> slice = select_cases(library, checks, o.case_names, shard);

    prepare_output_folder(o.out);
    const std::vector<RunJob> jobs = validation_jobs(slice, checks, o.update_baseline);
    require_room_for(o.out, estimated_output_bytes(jobs, 0), jobs.size());
    // ball.csv as the runs go
    const auto results = run_jobs(jobs, o.jobs, {}, {0, o.out}, progress);
    // The converged truth (cached in OUT/converged) joins the results as engine `converged`.
    const std::vector<CaseTruth> truths =
        case_truths(cases_needing_truth(slice, checks), output_path(o.out, {"converged"}), o.jobs, progress);
    std::vector<EngineResult> judged = results;
    for (const auto& t : truths) judged.push_back(converged_result(t));

    std::string baseline_message;
    if (o.update_baseline) baseline_message = update_baseline(baseline_path, baseline, results, checks, truths);
    Verdict verdict = judge(slice, checks, judged, baseline, truths);
    for (const auto& r : results)
        for (const auto& note : r.notes) verdict.notes.push_back(r.case_name + " " + r.engine + ": " + note);
    verdict.baseline_message = baseline_message;

    write_run_info(o.out, current_run_info(o.command_line, overrides), cases_dir);
    write_trajectories(o.out, results);
    write_metrics(o.out, judged);
    write_truth_table(output_path(o.out, {"truth.csv"}), truths);
    write_failures(o.out, verdict.failures);
    write_check_results(output_path(o.out, {"checks.csv"}), verdict.outcomes);
    write_junit(o.out);  // from the files just written, as `tramp merge` does
    if (o.random > 0) verdict.random_summary = random_summary(verdict.outcomes, truths, o.seed, random.limits);
    return verdict;
}

}  // namespace tramp
