// tramp validate (docs/cli.md): parses its flags, runs validation/validation.hpp's run_validation
// and prints the Verdict — one line per failed job and per check, then the totals; the exit status
// is the Verdict's.
#include "app/commands.hpp"
#include "app/numeric_flag.hpp"
#include "app/progress.hpp"
#include "validation/validation.hpp"

#include <cmath>
#include <iostream>
#include <memory>

namespace tramp::app {

namespace {

int validate(const ValidationOptions& o) {
    ProgressLine progress;  // the jobs, then the truth runs not cached (and before them --random's)
    const Verdict verdict = run_validation(o, &progress);
    progress.finish();
    for (const auto& note : verdict.notes) std::cerr << "tramp: " << note << "\n";
    if (!verdict.baseline_message.empty()) std::cout << verdict.baseline_message << "\n";
    for (const auto& f : verdict.failures) std::cout << "FAILED  " << format_failure(f) << "\n";
    for (const auto& outcome : verdict.outcomes) std::cout << format_check_line(outcome) << "\n";
    std::cout << format_totals(verdict.totals);
    if (!verdict.failures.empty())
        std::cout << "; " << verdict.failures.size() << " job stage(s) failed (failures.csv)";
    std::cout << "\n";
    if (verdict.diagnosis_runs > 0)  // stderr, as a machine cost: stdout is the same on every machine
        std::cerr << "tramp: what broke took " << verdict.diagnosis_runs << " probe runs, "
                  << std::lround(verdict.diagnosis_seconds * 10) / 10.0 << " s\n";
    if (!verdict.diagnosis.empty()) std::cout << "what broke:\n";
    for (const auto& paragraph : diagnosis_paragraphs(verdict.diagnosis)) std::cout << "  " << paragraph << "\n";
    std::cout << verdict.random_summary;
    return verdict.exit_status();
}

}  // namespace

Command add_validate_command(CLI::App& app) {
    auto options = std::make_shared<ValidationOptions>();
    auto selection = std::make_shared<CaseSelection>();
    auto out = std::make_shared<std::string>("out");
    CLI::App* command = app.add_subcommand("validate", "run what cases/checks.csv needs and judge every check");
    add_case_selection(*command, *selection);
    command->add_option("-j,--jobs", options->jobs, "cases run in parallel")->check(whole_number_from(1));
    command->add_option("--shard", options->shard, "take every N-th case starting at the K-th (K/N, 1 <= K <= N)");
    command->add_option("--out", *out, "output folder")->capture_default_str();
    command->add_flag("--update-baseline", options->update_baseline, "rewrite cases/baseline.csv from this run");
    command->add_option("--random", options->random, "validate N scenes drawn at random against the converged truth")
        ->check(whole_number_from(1));
    command->add_option("--seed", options->seed, "seed of --random")
        ->check(whole_number_from<std::uint64_t>(0))
        ->capture_default_str();
    return {command, [options, selection, out, command] {
                options->out = *out;
                options->cases_dir = selection->cases_dir;
                options->case_names = selection->case_names;
                options->overrides = selection->overrides;
                options->command_line = "tramp validate " + join_arguments(*command);
                return validate(*options);
            }};
}

}  // namespace tramp::app
