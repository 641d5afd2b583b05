// Every row of cases/checks.csv is its own test, so `ctest -L validation` names each check. The
// converged truth comes from the cache the validation_truth fixture filled.
#include "suite/case_table.hpp"
#include "suite/checks.hpp"
#include "suite/horizon.hpp"
#include "suite/runner.hpp"
#include "suite/truth.hpp"
#include "tests/validation/truth_cache.hpp"

#include <gtest/gtest.h>

#include <map>

namespace tramp {
namespace {

const std::filesystem::path& kCases = kValidationCases;

const CaseLibrary& library() {
    static const CaseLibrary cases = load_cases(kCases);
    return cases;
}

std::vector<CheckSpec> all_checks() { return load_checks(kCases / "checks.csv", library()); }

// The case's truth, read from the shared cache (computed there only if the fixture did not run).
std::vector<CaseTruth> truth_for(const std::string& case_name) {
    const CaseSpec& spec = library().find(case_name);
    return case_truths(cases_needing_truth({&spec}, all_checks()), kValidationTruthCache, 1);
}

// ctest runs each check in its own process; within one, a case's engines run once.
const std::vector<EngineResult>& results_for(const std::string& case_name) {
    static std::map<std::string, std::vector<EngineResult>> cache;
    auto found = cache.find(case_name);
    if (found != cache.end()) return found->second;
    const CaseSpec& spec = library().find(case_name);
    std::vector<EngineResult> results;
    for (const auto& engine : engines_needed(all_checks(), case_name)) results.push_back(run_engine(spec, engine));
    for (const auto& t : truth_for(case_name)) results.push_back(converged_result(t));
    return cache.emplace(case_name, std::move(results)).first->second;
}

class Check : public ::testing::TestWithParam<CheckSpec> {};

TEST_P(Check, Holds) {
    const CheckSpec& check = GetParam();
    CheckResult r = evaluate_check(check, results_for(check.case_name), load_baseline(kCases / "baseline.csv"));
    apply_horizon(r, truth_for(check.case_name));   // a check past the horizon fails as UNPREDICTABLE
    EXPECT_TRUE(r.pass) << format_check_line(r) << "\n  (cases/checks.csv line " << check.line << ")";
}

std::string test_name(const ::testing::TestParamInfo<CheckSpec>& info) {
    std::string name = info.param.id();
    for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return name;
}

INSTANTIATE_TEST_SUITE_P(Table, Check, ::testing::ValuesIn(all_checks()), test_name);

}  // namespace
}  // namespace tramp
