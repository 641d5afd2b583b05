// The validation_run fixture: runs, once, what `tramp validate` runs for every case cases/checks.csv
// checks that is not tagged hard (those run under `ctest -L stability`): each engine a check
// reads, with the stages its checks need, and the converged truth of those cases, into the build
// tree (metrics.csv with the `converged` rows, truth.csv, failures.csv, the truth cache), so that
// each validation test only judges its row (tests/validation/checks_test.cpp). Exits 0 whatever
// the checks say: judging is the tests' part.
#include "suite/case_table.hpp"
#include "suite/checks.hpp"
#include "suite/horizon.hpp"
#include "suite/output_paths.hpp"
#include "suite/runner.hpp"
#include "suite/truth.hpp"
#include "tests/validation/validation_run.hpp"

#include <iostream>

int main() {
    using namespace tramp;
    try {
        const CaseLibrary library = load_cases(kValidationCases);
        const std::vector<CheckSpec> checks = load_checks(kValidationCases / "checks.csv", library);
        std::vector<const CaseSpec*> checked;
        for (const auto& c : library.cases)
            if (!c.has_tag("hard") && !engines_needed(checks, c.name).empty()) checked.push_back(&c);
        const std::vector<RunJob> jobs = validation_jobs(checked, checks);
        prepare_output_folder(kValidationRun);
        std::vector<EngineResult> results = run_jobs(jobs, 2);
        write_failures(kValidationRun, unexpected_failures(results, checks));
        const auto truths =
            case_truths(cases_needing_truth(checked, checks), output_path(kValidationRun, {"converged"}), 2);
        for (const auto& t : truths) results.push_back(converged_result(t));
        write_metrics(kValidationRun, results);
        write_truth_table(output_path(kValidationRun, {"truth.csv"}), truths);
        std::cout << jobs.size() << " engine runs and " << truths.size() << " truths in " << kValidationRun.string()
                  << "\n";
        return 0;
    } catch (const std::exception& e) {
        std::cerr << "validation_run: " << e.what() << "\n";
        return 1;
    }
}
