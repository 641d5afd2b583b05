// tramp: the command line of trampoline-validate (docs/cli.md). Parses arguments and calls
// validation/, studies/, runs/ and reports/; exit 0 all good, 1 a check or a job failed (the results
// are written), 2 bad input or usage found before anything ran.
#include "app/commands.hpp"
#include "core/engine_names.hpp"
#include "runs/run_info.hpp"

#include <iostream>
#include <stdexcept>

int main(int argc, char** argv) {
    CLI::App app{"trampoline-validate: the spring–dashpot trampoline model judged by its engines (" +
                 tramp::engine_list() + ")"};
    app.require_subcommand(1);
    app.set_version_flag(
        "--version", [] { return tramp::version_text(); },
        "Print the versions of tramp (with its git commit), Bullet and MuJoCo, and exit");
    const std::vector<tramp::app::Command> commands = {
        tramp::app::add_run_command(app),    tramp::app::add_validate_command(app), tramp::app::add_sweep_command(app),
        tramp::app::add_bench_command(app),  tramp::app::add_report_command(app),   tramp::app::add_merge_command(app),
        tramp::app::add_detect_command(app),
    };
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForVersion& e) {
        std::cout << e.what();
        return 0;
    } catch (const CLI::CallForHelp&) {
        std::cout << app.help();
        return 0;
    } catch (const CLI::ParseError& e) {
        std::cerr << "tramp: " << e.what() << " (see tramp --help)\n";
        return 2;
    }
    try {
        for (const auto& command : commands)
            if (command.parser->parsed()) return command.action();
        return 2;
    } catch (const std::exception& e) {
        // Bad input, an unstable dt (tramp run), an unwritable output folder: one line.
        std::cerr << "tramp: " << e.what() << "\n";
        return 2;
    }
}
