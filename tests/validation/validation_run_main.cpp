// The validation_run fixture: runs, once, every engine cases/checks.csv names on every case it
// checks, and the converged truth of those cases, into the build tree (metrics.csv with the
// `converged` rows, truth.csv, the truth cache), so that each validation test only judges its row
// (tests/validation/checks_test.cpp). Exits 0 whatever the checks say: judging is the tests' part.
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
        std::vector<RunJob> jobs;
        for (const auto& c : library.cases)
            for (const auto& engine : engines_needed(checks, c.name)) {
                if (checked.empty() || checked.back() != &c) checked.push_back(&c);
                jobs.push_back({&c, engine});
            }
        prepare_output_folder(kValidationRun);
        std::vector<EngineResult> results = run_jobs(jobs, 2);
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
