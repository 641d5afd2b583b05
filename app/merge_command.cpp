// tramp merge: joins the output folders of shards (or of any runs of disjoint cases) into one, so
// a sharded validation gives one report and one junit.xml (validation/merge.hpp). A mismatch — another
// commit, engine version, case table or --set, a case in two folders — is bad input (exit 2),
// found before anything is written.
#include "app/commands.hpp"
#include "validation/merge.hpp"

#include <iostream>
#include <memory>

namespace tramp::app {

namespace {

struct MergeOptions {
    std::vector<std::string> inputs;
    std::string out = "out";
    std::string command_line;
};

int merge(const MergeOptions& o) {
    std::vector<std::filesystem::path> inputs(o.inputs.begin(), o.inputs.end());
    merge_outputs(inputs, o.out, o.command_line);
    std::cout << "merged " << inputs.size() << " folder(s) into " << o.out << "\n";
    return 0;
}

}  // namespace

Command add_merge_command(CLI::App& app) {
    auto options = std::make_shared<MergeOptions>();
    CLI::App* command =
        app.add_subcommand("merge", "join the output folders of shards (or runs of disjoint cases) into one");
    command->add_option("dirs", options->inputs, "output folders of tramp run or validate")->required();
    command->add_option("--out", options->out, "output folder")->capture_default_str();
    return {command, [options, command] {
                options->command_line = "tramp merge " + join_arguments(*command);
                return merge(*options);
            }};
}

}  // namespace tramp::app
