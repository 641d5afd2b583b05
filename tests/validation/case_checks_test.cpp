// Every row of cases/checks.csv on an ordinary case is its own test, so `ctest -L validation` names
// each check (the rows of the cases tagged hard run under `ctest -L stability`,
// tests/stability/hard_cases_test.cpp). The engines and the converged truth ran once, in the
// validation_run fixture; each test reads their values from its metrics.csv (exact to the bit:
// numbers are written as the shortest text that reads back as the same double) and judges its row
// as `tramp validate` does. A job that failed there fails its case's NoJobFailed test.
#include "runs/runner.hpp"
#include "tables/case_table.hpp"
#include "tables/csv.hpp"
#include "tables/output_paths.hpp"
#include "tests/validation/validation_run.hpp"
#include "truth/truth.hpp"
#include "validation/checks.hpp"
#include "validation/horizon.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>

namespace tramp {
namespace {

const std::filesystem::path& kCases = kValidationCases;

const CaseLibrary& library() {
    static const CaseLibrary cases = load_cases(kCases);
    return cases;
}

std::vector<CheckSpec> all_checks() { return load_checks(kCases / "checks.csv", library()); }

// The rows of the cases not tagged hard.
std::vector<CheckSpec> ordinary_checks() {
    std::vector<CheckSpec> rows;
    for (const auto& c : all_checks())
        if (!library().find(c.case_name).has_tag("hard")) rows.push_back(c);
    return rows;
}

// The fixture's results of one case, engine `converged` among them.
std::vector<EngineResult> results_for(const std::string& case_name) {
    static const std::map<std::pair<std::string, std::string>, Metrics> values = [] {
        std::map<std::pair<std::string, std::string>, Metrics> v;
        const csv::Table table = csv::read_file(output_path(kValidationRun, {"metrics.csv"}));
        for (const auto& row : table.rows)
            v[{row.cells.at(0).text, row.cells.at(1).text}].push_back(
                {row.cells.at(2).text, csv::parse_number(row.cells.at(3), table.file, "value")});
        return v;
    }();
    std::vector<EngineResult> results;
    for (const auto& [key, metrics] : values)
        if (key.first == case_name) {
            EngineResult r;
            r.case_name = key.first;
            r.engine = key.second;
            r.metrics = metrics;
            results.push_back(std::move(r));
        }
    return results;
}

// The case's truth, from the fixture's cache (computed there, once, only if the fixture did not run).
std::vector<CaseTruth> truth_for(const std::string& case_name) {
    const CaseSpec& spec = library().find(case_name);
    return case_truths(cases_needing_truth({&spec}, all_checks()), output_path(kValidationRun, {"converged"}), 1);
}

class Check : public ::testing::TestWithParam<CheckSpec> {};

TEST_P(Check, Holds) {
    const CheckSpec& check = GetParam();
    CheckResult r = evaluate_check(check, results_for(check.case_name), load_baseline(kCases / "baseline.csv"));
    apply_horizon(r, truth_for(check.case_name));  // a check past the horizon fails as UNPREDICTABLE
    EXPECT_TRUE(r.passed()) << format_check_line(r) << "\n  (cases/checks.csv line " << check.line << ")";
}

std::string test_name(const ::testing::TestParamInfo<CheckSpec>& info) {
    std::string name = info.param.id();
    for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return name;
}

INSTANTIATE_TEST_SUITE_P(Table, Check, ::testing::ValuesIn(ordinary_checks()), test_name);

// The fixture's failures.csv, as validate writes it: a failed job fails validation even where no
// check reads the stage that failed.
class CaseJobs : public ::testing::TestWithParam<std::string> {};

TEST_P(CaseJobs, NoJobFailed) {
    const csv::Table failures = csv::read_file(output_path(kValidationRun, {"failures.csv"}));
    for (const auto& row : failures.rows)
        if (row.cells.at(0).text == GetParam())
            ADD_FAILURE() << row.cells.at(1).text << " " << row.cells.at(2).text << " at t = " << row.cells.at(3).text
                          << " s: " << row.cells.at(4).text;
}

std::vector<std::string> ordinary_cases() {
    std::vector<std::string> names;
    for (const auto& c : ordinary_checks())
        if (std::find(names.begin(), names.end(), c.case_name) == names.end()) names.push_back(c.case_name);
    return names;
}

INSTANTIATE_TEST_SUITE_P(Table, CaseJobs, ::testing::ValuesIn(ordinary_cases()),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace tramp
