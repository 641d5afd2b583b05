// The baseline guard bites: a deliberate model change fails validation.
#include "runs/runner.hpp"
#include "tables/case_table.hpp"
#include "validation/checks.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

namespace tramp {
namespace {

const std::filesystem::path kCases = std::filesystem::path(TRAMP_SOURCE_DIR) / "cases";

TEST(BaselineGuard, FivePercentStifferLinksFailTheBaselineChecks) {
    // stiffness 500 → 525 N/m makes the static sag 5% smaller and changes every bounce: far
    // outside the baseline tolerances, which only absorb round-off.
    const CaseLibrary changed = load_cases(kCases, {{"stiffness", "525"}}, {"seed_drop"});
    const std::vector<CheckSpec> checks = load_checks(kCases / "checks.csv", load_cases(kCases));
    const std::vector<EngineResult> results = {run_engine(changed.cases.front(), "model")};
    const Baseline baseline = load_baseline(kCases / "baseline.csv");
    int baseline_checks = 0, failed = 0;
    for (const auto& check : checks) {
        if (check.case_name != "seed_drop" || check.reference != "baseline") continue;
        ++baseline_checks;
        failed += !evaluate_check(check, results, baseline).passed();
    }
    ASSERT_GT(baseline_checks, 3);
    EXPECT_GT(failed, baseline_checks / 2);
}

TEST(BaselineGuard, ValidateExitsOneWithTheChange) {
    const auto out = std::filesystem::temp_directory_path() / "tramp_guard_test";
    const std::string command = std::string(TRAMP_EXE) + " validate --case seed_drop --set stiffness=525 --out " +
        out.string() + " > " + (out.string() + ".log") + " 2>&1";
    const int status = std::system(command.c_str());
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 1);
    const int unchanged = std::system(
        (std::string(TRAMP_EXE) + " validate --case seed_drop --out " + out.string() + " > /dev/null 2>&1").c_str());
    EXPECT_EQ(WEXITSTATUS(unchanged), 0);
}

}  // namespace
}  // namespace tramp
