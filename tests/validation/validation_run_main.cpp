// The validation_run fixture: runs, once, `tramp validate`'s run_validation on every case
// cases/checks.csv checks that is not tagged hard (those run under `ctest -L stability`): each
// engine a check reads, with the stages its checks need, and the converged truth of those cases,
// into the build tree (metrics.csv with the `converged` rows, truth.csv, failures.csv, the truth
// cache, and the rest of validate's output folder), so that each validation test only judges its
// row (tests/validation/case_checks_test.cpp). Exits 0 whatever the checks say: judging is the
// tests' part.
#include "tables/case_table.hpp"
#include "tests/validation/validation_run.hpp"
#include "validation/checks.hpp"
#include "validation/validation.hpp"

#include <iostream>

int main() {
    using namespace tramp;
    try {
        const CaseLibrary library = load_cases(kValidationCases);
        const std::vector<CheckSpec> checks = load_checks(kValidationCases / "checks.csv", library);
        ValidationOptions options;
        options.cases_dir = kValidationCases;
        options.out = kValidationRun;
        options.jobs = 2;
        options.command_line = "validation_run";
        for (const auto& c : library.cases)
            if (!c.has_tag("hard") && !engines_needed(checks, c.name).empty()) options.case_names.push_back(c.name);
        const Verdict verdict = run_validation(options);
        std::cout << verdict.outcomes.size() << " checks of " << options.case_names.size() << " cases in "
                  << kValidationRun.string() << "\n";
        return 0;
    } catch (const std::exception& e) {
        std::cerr << "validation_run: " << e.what() << "\n";
        return 1;
    }
}
