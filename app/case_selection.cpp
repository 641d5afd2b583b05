#include "app/commands.hpp"

namespace tramp::app {

void add_case_selection(CLI::App& command, CaseSelection& selection) {
    selection.cases_dir = TRAMP_DEFAULT_CASES_DIR;
    command.add_option("--cases", selection.cases_dir, "folder with scenes.csv and cases.csv")->capture_default_str();
    command.add_option("--case", selection.case_names, "run only this case (repeatable)");
    command.add_option("--set", selection.overrides,
                       "override a cases.csv or scenes.csv column: KEY=VALUE, KEY*=FACTOR, or ENGINE:KEY=VALUE / "
                       "ENGINE:KEY*=FACTOR for one engine alone (repeatable)");
}

std::string join_arguments(const CLI::App& command) {
    std::string text;
    for (const CLI::Option* option : command.get_options()) {
        if (option->count() == 0 || option->get_name() == "--help") continue;
        const std::string name = option->get_name(false, true).substr(0, option->get_name(false, true).find(','));
        if (option->get_expected_min() == 0) {
            text += (text.empty() ? "" : " ") + name;
            continue;
        }
        // A positional argument (merge's folders) is typed without a name.
        const std::string prefix = option->nonpositional() ? name + " " : "";
        for (const auto& value : option->results()) text += (text.empty() ? "" : " ") + prefix + value;
    }
    return text;
}

}  // namespace tramp::app
