// tramp detect (docs/cli.md): parses its flags, runs validation/detect.hpp's run_detect and prints
// each parameter's smallest caught change as it is found; exit 1 when the cases fail validation
// with nothing changed (then there is nothing to measure).
#include "app/commands.hpp"
#include "app/numeric_flag.hpp"
#include "app/progress.hpp"
#include "tables/csv.hpp"
#include "validation/detect.hpp"

#include <iostream>
#include <memory>

namespace tramp::app {

namespace {

int detect(const DetectOptions& o) {
    ProgressLine progress;  // the unchanged validation's jobs and truth runs
    auto report = [&o](const std::string& parameter, double change, const std::optional<std::string>& check) {
        std::cerr << "tramp: " << o.engine << ":" << parameter << " " << csv::format_number(change) << ": "
                  << (!check               ? "outside the parameter's domain"
                          : check->empty() ? "passes"
                                           : "caught by " + *check)
                  << "\n";
    };
    const Detection d = run_detect(o, &progress, report);
    progress.finish();
    if (!d.unchanged_failure.empty()) {
        std::cout << "the cases fail validation with nothing changed (first: " << d.unchanged_failure
                  << "): nothing to measure\n";
        return 1;
    }
    for (const auto& row : d.rows)
        std::cout << row.parameter << "  "
                  << (row.smallest_relative_change
                          ? csv::format_number(*row.smallest_relative_change) + "  " + row.check
                          : "none up to " + csv::format_number(o.largest))
                  << "\n";
    return 0;
}

}  // namespace

Command add_detect_command(CLI::App& app) {
    auto options = std::make_shared<DetectOptions>();
    auto selection = std::make_shared<CaseSelection>();
    auto out = std::make_shared<std::string>("out");
    CLI::App* command =
        app.add_subcommand("detect", "the smallest change of each parameter, in the model alone, that validation sees");
    add_case_selection(*command, *selection);
    command->add_option("-j,--jobs", options->jobs, "cases run in parallel")->check(whole_number_from(1));
    command->add_option("--out", *out, "output folder")->capture_default_str();
    return {command, [options, selection, out, command] {
                options->out = *out;
                options->cases_dir = selection->cases_dir;
                options->case_names = selection->case_names;
                options->overrides = selection->overrides;
                options->command_line = "tramp detect " + join_arguments(*command);
                return detect(*options);
            }};
}

}  // namespace tramp::app
