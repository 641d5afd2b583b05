// tramp validate: runs what cases/checks.csv needs and the converged truth, prints one line per
// check, writes OUT/checks.csv and OUT/truth.csv (and what `run` writes), exits 1 on any check
// that did not pass, UNPREDICTABLE included.
#include "app/commands.hpp"
#include "suite/case_table.hpp"
#include "suite/checks.hpp"
#include "suite/horizon.hpp"
#include "suite/output_paths.hpp"
#include "suite/random_scenes.hpp"
#include "suite/run_info.hpp"
#include "suite/runner.hpp"
#include "suite/selection.hpp"
#include "suite/truth.hpp"

#include <algorithm>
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
    int random = 0;           // --random N: N scenes drawn by suite/random_scenes.hpp instead of the tables
    std::uint64_t seed = 1;
    std::string command_line;
};

int validate(const ValidateOptions& o) {
    std::vector<Override> overrides;
    for (const auto& text : o.selection.overrides) overrides.push_back(parse_override(text));
    std::filesystem::path cases_dir = o.selection.cases_dir;
    if (o.random > 0) {   // scenes nobody tuned, written as ordinary tables into OUT/random and validated
        if (!o.selection.case_names.empty() || !overrides.empty() || o.update_baseline)
            throw InputError("--random takes no --case, --set or --update-baseline (rerun a drawn case with --cases OUT/random)");
        prepare_output_folder(o.out);
        cases_dir = write_random_tables(o.out, {o.random, o.seed, o.jobs});
    }
    const CaseLibrary library = load_cases(cases_dir, overrides);
    const std::vector<CheckSpec> checks = load_checks(cases_dir / "checks.csv", library);

    const std::vector<const CaseSpec*> slice =
        select_cases(library, checks, o.selection.case_names, parse_shard(o.shard));

    prepare_output_folder(o.out);
    std::vector<RunJob> jobs;
    for (const CaseSpec* c : slice)
        for (const auto& engine : engines_needed(checks, c->name)) {
            preflight(*c, engine);
            jobs.push_back({c, engine});
        }
    const auto results = run_jobs(jobs, o.jobs, [](int done, int total, const RunJob& job) {
        report_progress(done, total, job.spec->name + " " + job.engine);
    });
    for (const auto& r : results)
        for (const auto& note : r.notes) std::cerr << "tramp: " << r.case_name << " " << r.engine << ": " << note << "\n";
    // The converged truth (cached in OUT/converged) joins the results as engine `converged`.
    const std::vector<CaseTruth> truths =
        case_truths(cases_needing_truth(slice, checks), output_path(o.out, {"converged"}), o.jobs);
    std::vector<EngineResult> judged = results;
    for (const auto& t : truths) judged.push_back(converged_result(t));

    const std::filesystem::path baseline_path = cases_dir / "baseline.csv";
    Baseline baseline = load_baseline(baseline_path);
    if (o.update_baseline) {
        bless(baseline, predictable_only(results, truths));   // never a metric past the horizon
        write_baseline(baseline_path, baseline);
        std::cout << "updated " << baseline_path.string() << " (" << baseline.size() << " values)\n";
    }

    std::vector<CheckResult> outcomes;
    for (const auto& check : checks) {
        const bool in_slice = std::any_of(slice.begin(), slice.end(), [&](const CaseSpec* c) { return c->name == check.case_name; });
        if (!in_slice) continue;
        outcomes.push_back(evaluate_check(check, judged, baseline));
        apply_horizon(outcomes.back(), truths);
        std::cout << format_check_line(outcomes.back()) << "\n";
    }
    write_run_info(o.out, current_run_info(o.command_line), cases_dir);
    write_trajectories(o.out, results);
    write_metrics(o.out, judged);
    write_truth_table(output_path(o.out, {"truth.csv"}), truths);
    write_check_results(output_path(o.out, {"checks.csv"}), outcomes);
    const CheckTotals totals = tally(outcomes);
    std::cout << format_totals(totals) << "\n";
    if (o.random > 0) std::cout << random_summary(outcomes, truths, o.seed);
    return totals.all_passed() ? 0 : 1;
}

}  // namespace

Command add_validate_command(CLI::App& app) {
    auto options = std::make_shared<ValidateOptions>();
    CLI::App* command = app.add_subcommand("validate", "run what cases/checks.csv needs and judge every check");
    add_case_selection(*command, options->selection);
    command->add_option("-j,--jobs", options->jobs, "cases run in parallel")->check(CLI::PositiveNumber);
    command->add_option("--shard", options->shard, "take every N-th case starting at the K-th (K/N, 1 <= K <= N)");
    command->add_option("--out", options->out, "output folder")->capture_default_str();
    command->add_flag("--update-baseline", options->update_baseline, "rewrite cases/baseline.csv from this run");
    command->add_option("--random", options->random, "validate N scenes drawn at random against the converged truth")
        ->check(CLI::PositiveNumber);
    command->add_option("--seed", options->seed, "seed of --random")->capture_default_str();
    return {command, [options, command] {
                options->command_line = "tramp validate " + join_arguments(*command);
                return validate(*options);
            }};
}

}  // namespace tramp::app
