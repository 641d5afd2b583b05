// tramp run: every selected case on its engines; writes OUT/metrics.csv, OUT/failures.csv and the
// trajectories. A dt the stability estimate refuses is bad input (exit 2, before anything runs); a
// job that fails while it runs is a result (failures.csv, exit 1), and the others still run.
#include "app/commands.hpp"
#include "app/numeric_flag.hpp"
#include "app/progress.hpp"
#include "runs/output_budget.hpp"
#include "runs/run_info.hpp"
#include "runs/runner.hpp"
#include "tables/case_table.hpp"
#include "tables/output_paths.hpp"

#include <iostream>
#include <memory>

namespace tramp::app {

namespace {

struct RunOptions {
    CaseSelection selection;
    std::vector<std::string> engines;
    int frames = 0;
    bool allow_slow = false;  // run what the time estimate would refuse

    int jobs = 1;
    std::string out = "out";
    std::string command_line;
};

int run(const RunOptions& o) {
    std::vector<Override> overrides;
    for (const auto& text : o.selection.overrides) overrides.push_back(parse_override(text));
    const CaseLibrary library = load_cases(o.selection.cases_dir, overrides, o.selection.case_names);
    prepare_output_folder(o.out);
    std::vector<RunJob> jobs;
    for (const auto& c : library.cases)
        for (const auto& engine : engines_for(c, o.engines)) {
            preflight(c, engine, o.allow_slow);
            jobs.push_back({&c, engine});
        }
    require_room_for(o.out, estimated_output_bytes(jobs, o.frames), jobs.size());
    ProgressLine progress;
    const auto results = run_jobs(jobs, o.jobs, {}, {o.frames, o.out}, &progress);
    progress.finish();
    for (const auto& r : results)
        for (const auto& note : r.notes)
            std::cerr << "tramp: " << r.case_name << " " << r.engine << ": " << note << "\n";
    const std::vector<FailureRow> failures = failure_rows(results);
    for (const auto& f : failures) std::cerr << "tramp: FAILED " << format_failure(f) << "\n";
    write_run_info(o.out, current_run_info(o.command_line, overrides), o.selection.cases_dir);
    write_trajectories(o.out, results);
    write_metrics(output_path(o.out, {"metrics.csv"}), metric_rows(results));
    write_failures(output_path(o.out, {"failures.csv"}), failures);
    std::cout << "wrote " << output_path(o.out, {"metrics.csv"}).string() << " (" << results.size()
              << " case-engine runs";
    if (!failures.empty()) std::cout << "; " << failures.size() << " failed, see failures.csv";
    std::cout << ")\n";
    // The two costs apart (docs/metrics.md): the integration alone, and observing it for the metrics.
    for (const auto& r : results) {
        const auto integration = find_metric(r.metrics, "cpu_seconds");
        const auto observation = find_metric(r.metrics, "observe_seconds");
        if (integration && observation)
            std::cout << "  " << r.case_name << " " << r.engine << ": integration " << *integration
                      << " s CPU, observation " << *observation << " s\n";
    }
    return failures.empty() ? 0 : 1;
}

}  // namespace

Command add_run_command(CLI::App& app) {
    auto options = std::make_shared<RunOptions>();
    CLI::App* command = app.add_subcommand("run", "simulate cases, write metrics.csv and ball.csv per case and engine");
    add_case_selection(*command, options->selection);
    command->add_option("--engine", options->engines, "engine to run instead of the case's engines column (repeatable)")
        ->check(CLI::IsMember(known_engines()));
    command->add_option("--frames", options->frames, "also write every K-th step as VTK for ParaView (0: none)")
        ->check(whole_number_from(0));
    command->add_option("-j,--jobs", options->jobs, "cases run in parallel")->check(whole_number_from(1));
    command->add_flag("--allow-slow", options->allow_slow,
                      "run a case-engine pair whose estimated CPU time passes a minute instead of refusing it");
    command->add_option("--out", options->out, "output folder")->capture_default_str();
    return {command, [options, command] {
                options->command_line = "tramp run " + join_arguments(*command);
                return run(*options);
            }};
}

}  // namespace tramp::app
