// The validation_truth fixture: the converged truth of every case cases/checks.csv needs one of,
// computed into (or found in) the build tree's cache before the validation tests read it.
#include "suite/case_table.hpp"
#include "suite/checks.hpp"
#include "suite/horizon.hpp"
#include "suite/truth.hpp"
#include "tests/validation/truth_cache.hpp"

#include <iostream>

int main() {
    using namespace tramp;
    try {
        const CaseLibrary library = load_cases(kValidationCases);
        const std::vector<CheckSpec> checks = load_checks(kValidationCases / "checks.csv", library);
        std::vector<const CaseSpec*> all;
        for (const auto& c : library.cases) all.push_back(&c);
        const auto truths = case_truths(cases_needing_truth(all, checks), kValidationTruthCache, 2);
        std::cout << truths.size() << " truths in " << kValidationTruthCache.string() << "\n";
        return 0;
    } catch (const std::exception& e) {
        std::cerr << "validation_truth: " << e.what() << "\n";
        return 1;
    }
}
