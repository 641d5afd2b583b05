// tramp validate: runs what cases/checks.csv needs and the converged truth, prints one line per
// check, writes OUT/checks.csv, OUT/truth.csv and OUT/failures.csv (and what `run` writes), exits 1
// on any check that did not pass (UNPREDICTABLE included) or any job that failed. A job that fails
// — a blow-up, a relaxation that does not settle, an engine that throws or refuses its dt — is a
// result: the checks that needed it fail with its reason, and every other job still runs.
#include "app/commands.hpp"
#include "app/numeric_flag.hpp"
#include "app/progress.hpp"
#include "suite/case_table.hpp"
#include "suite/checks.hpp"
#include "suite/horizon.hpp"
#include "suite/output_budget.hpp"
#include "suite/junit.hpp"
#include "suite/output_paths.hpp"
#include "suite/random_scenes.hpp"
#include "suite/run_info.hpp"
#include "suite/runner.hpp"
#include "suite/selection.hpp"
#include "suite/truth.hpp"
#include "suite/validation.hpp"

#include <iostream>
#include <memory>

namespace tramp::app {

namespace {

struct ValidateOptions {
    CaseSelection selection;
    int jobs = 1;
    std::string shard;
    std::string out = "out";
    bool update_baseline = false;
    int random = 0;  // --random N: N scenes drawn by suite/random_scenes.hpp instead of the tables
    std::uint64_t seed = 1;
    std::string command_line;
};

int validate(const ValidateOptions& o) {
    std::vector<Override> overrides;
    for (const auto& text : o.selection.overrides) overrides.push_back(parse_override(text));
    const Shard shard = parse_shard(o.shard);
    std::filesystem::path cases_dir = o.selection.cases_dir;
    RandomValidation random;
    ProgressLine progress;  // the jobs, then the truth runs not cached (and before them --random's)
    if (o.random > 0) {  // scenes nobody tuned, written as ordinary tables into OUT/random and validated
        if (!o.selection.case_names.empty() || !overrides.empty() || o.update_baseline)
            throw InputError(
                "--random takes no --case, --set or --update-baseline (rerun a drawn case with --cases OUT/random)");
        prepare_output_folder(o.out);
        random = write_random_tables(o.out, {o.random, o.seed, o.jobs, &progress});
        cases_dir = random.folder;
    }
    const CaseLibrary library = load_cases(cases_dir, overrides);
    const std::vector<CheckSpec> checks = load_checks(cases_dir / "checks.csv", library);
    const std::filesystem::path baseline_path = cases_dir / "baseline.csv";
    Baseline baseline = load_baseline(baseline_path);
    const std::vector<const CaseSpec*> slice = select_cases(library, checks, o.selection.case_names, shard);

    prepare_output_folder(o.out);
    const std::vector<RunJob> jobs = validation_jobs(slice, checks, o.update_baseline);
    require_room_for(o.out, estimated_output_bytes(jobs, 0), jobs.size());
    // ball.csv as the runs go
    const auto results = run_jobs(jobs, o.jobs, {}, {0, o.out}, &progress);
    // The converged truth (cached in OUT/converged) joins the results as engine `converged`.
    const std::vector<CaseTruth> truths =
        case_truths(cases_needing_truth(slice, checks), output_path(o.out, {"converged"}), o.jobs, &progress);
    progress.finish();
    for (const auto& r : results)
        for (const auto& note : r.notes)
            std::cerr << "tramp: " << r.case_name << " " << r.engine << ": " << note << "\n";
    std::vector<EngineResult> judged = results;
    for (const auto& t : truths) judged.push_back(converged_result(t));

    // A failed job has no metrics: blessing it would erase its case's baseline.
    if (o.update_baseline) {
        if (const auto failed = unexpected_failures(results, checks); !failed.empty()) {
            std::cout << "not updating " << baseline_path.string() << ": " << failed.size()
                      << " job stage(s) failed (failures.csv)\n";
        } else {
            bless(baseline, predictable_only(results, truths));  // never a metric past the horizon
            write_baseline(baseline_path, baseline);
            std::cout << "updated " << baseline_path.string() << " (" << baseline.size() << " values)\n";
        }
    }

    const Verdict verdict = judge(slice, checks, judged, baseline, truths);
    for (const auto& f : verdict.failures) std::cout << "FAILED  " << format_failure(f) << "\n";
    for (const auto& outcome : verdict.outcomes) std::cout << format_check_line(outcome) << "\n";
    write_run_info(o.out, current_run_info(o.command_line, overrides), cases_dir);
    write_trajectories(o.out, results);
    write_metrics(o.out, judged);
    write_truth_table(output_path(o.out, {"truth.csv"}), truths);
    write_failures(o.out, verdict.failures);
    write_check_results(output_path(o.out, {"checks.csv"}), verdict.outcomes);
    write_junit(o.out);  // from the files just written, as `tramp merge` does
    const CheckTotals totals = tally(verdict.outcomes);
    std::cout << format_totals(totals);
    if (!verdict.failures.empty())
        std::cout << "; " << verdict.failures.size() << " job stage(s) failed (failures.csv)";
    std::cout << "\n";
    if (o.random > 0) std::cout << random_summary(verdict.outcomes, truths, o.seed, random.limits);
    return totals.all_passed() && verdict.failures.empty() ? 0 : 1;
}

}  // namespace

Command add_validate_command(CLI::App& app) {
    auto options = std::make_shared<ValidateOptions>();
    CLI::App* command = app.add_subcommand("validate", "run what cases/checks.csv needs and judge every check");
    add_case_selection(*command, options->selection);
    command->add_option("-j,--jobs", options->jobs, "cases run in parallel")->check(whole_number_from(1));
    command->add_option("--shard", options->shard, "take every N-th case starting at the K-th (K/N, 1 <= K <= N)");
    command->add_option("--out", options->out, "output folder")->capture_default_str();
    command->add_flag("--update-baseline", options->update_baseline, "rewrite cases/baseline.csv from this run");
    command->add_option("--random", options->random, "validate N scenes drawn at random against the converged truth")
        ->check(whole_number_from(1));
    command->add_option("--seed", options->seed, "seed of --random")
        ->check(whole_number_from<std::uint64_t>(0))
        ->capture_default_str();
    return {command, [options, command] {
                options->command_line = "tramp validate " + join_arguments(*command);
                return validate(*options);
            }};
}

}  // namespace tramp::app
