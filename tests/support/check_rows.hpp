// The rows of cases/checks.csv as tests, judged as `tramp validate` judges them (validation/validation):
// `ctest -L validation` takes the rows of the ordinary cases, `ctest -L stability` those of the
// cases tagged hard. Within one test process a case's jobs run once.
#pragma once

#include "tables/case_table.hpp"
#include "validation/checks.hpp"
#include "validation/validation.hpp"

#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace tramp::test {

inline const std::filesystem::path kCasesFolder = std::filesystem::path(TRAMP_SOURCE_DIR) / "cases";

inline const CaseLibrary& case_library() {
    static const CaseLibrary cases = load_cases(kCasesFolder);
    return cases;
}

inline const std::vector<CheckSpec>& all_checks() {
    static const std::vector<CheckSpec> checks = load_checks(kCasesFolder / "checks.csv", case_library());
    return checks;
}

// The checks of the cases that are (hard = true) or are not tagged hard.
inline std::vector<CheckSpec> check_rows(bool hard) {
    std::vector<CheckSpec> rows;
    for (const auto& c : all_checks())
        if (case_library().find(c.case_name).has_tag("hard") == hard) rows.push_back(c);
    return rows;
}

// The jobs validate runs for one case, run once per process.
inline const std::vector<EngineResult>& results_for(const std::string& case_name) {
    static std::map<std::string, std::vector<EngineResult>> cache;
    auto found = cache.find(case_name);
    if (found != cache.end()) return found->second;
    const std::vector<const CaseSpec*> cases = {&case_library().find(case_name)};
    return cache.emplace(case_name, run_jobs(validation_jobs(cases, all_checks()), 1)).first->second;
}

// validate's verdict on one case: its checks and the failures no check expects.
inline Verdict verdict_for(const std::string& case_name) {
    const std::vector<const CaseSpec*> cases = {&case_library().find(case_name)};
    return judge(cases, all_checks(), results_for(case_name), load_baseline(kCasesFolder / "baseline.csv"));
}

inline std::string check_test_name(const ::testing::TestParamInfo<CheckSpec>& info) {
    std::string name = info.param.id();
    for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return name;
}

// The names of the cases with a check among `rows`, once each.
inline std::vector<std::string> cases_of(const std::vector<CheckSpec>& rows) {
    std::vector<std::string> names;
    for (const auto& c : rows)
        if (std::find(names.begin(), names.end(), c.case_name) == names.end()) names.push_back(c.case_name);
    return names;
}

}  // namespace tramp::test
