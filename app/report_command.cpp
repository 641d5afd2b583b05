// tramp report: renders OUT/report.html and OUT/report.md from the tables a run or validate left
// in OUT; it runs no engine, so a report can be redrawn from an archived output folder.
#include "app/commands.hpp"
#include "reports/report.hpp"

#include <iostream>
#include <memory>

namespace tramp::app {

namespace {

struct ReportOptions {
    std::string out = "out";
};

int report(const ReportOptions& o) {
    const auto files = reports::write_report(o.out);
    std::cout << "wrote " << files.html.string() << " and " << files.markdown.string() << "\n";
    return 0;
}

}  // namespace

Command add_report_command(CLI::App& app) {
    auto options = std::make_shared<ReportOptions>();
    CLI::App* command =
        app.add_subcommand("report", "render report.html and report.md from the tables of a run's output folder");
    command->add_option("--out", options->out, "output folder of tramp run or tramp validate")->capture_default_str();
    return {command, [options] { return report(*options); }};
}

}  // namespace tramp::app
