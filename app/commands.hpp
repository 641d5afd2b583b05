// The `tramp` subcommands. Each registers its options on the CLI11 app and returns the action to
// run once parsing succeeded; actions return the exit status (0 good, 1 a check or a job failed)
// and throw InputError for bad input (exit 2).
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace tramp::app {

using Action = std::function<int()>;

struct Command {
    CLI::App* parser;
    Action action;
};

// Options shared by the commands that select cases.
struct CaseSelection {
    std::string cases_dir;
    std::vector<std::string> case_names;
    std::vector<std::string> overrides;
};
void add_case_selection(CLI::App& command, CaseSelection& selection);

Command add_run_command(CLI::App& app);
Command add_validate_command(CLI::App& app);
Command add_sweep_command(CLI::App& app);
Command add_bench_command(CLI::App& app);
Command add_report_command(CLI::App& app);
Command add_merge_command(CLI::App& app);
Command add_detect_command(CLI::App& app);

// The parsed options of a subcommand, as they would be typed again.
std::string join_arguments(const CLI::App& command);

}  // namespace tramp::app
