// `tramp validate --random N --seed S` (issue 13): scenes nobody tuned, every engine against the
// converged truth inside the horizon. CI runs this fixed seed; a failure names the drawn case
// (its name carries the seed) and can be rerun from OUT/random by name.
#include "tests/support/process.hpp"

#include <gtest/gtest.h>

#include <filesystem>

namespace tramp {
namespace {

TEST(RandomValidation, FixedSeedPassesAndAFailureCanBeRerunByName) {
    test::TempFolder dir;
    const auto out = dir.path() / "out";
    const std::string tramp = std::string("'") + TRAMP_EXE + "' ";
    const test::Outcome o = test::run_command(tramp + "validate --random 4 --seed 1 -j 2 --out '" + out.string() + "'", dir.path());
    EXPECT_EQ(o.status, 0) << o.out << o.err;
    EXPECT_NE(o.out.find("random seed 1: 4 scenes"), std::string::npos) << o.out;
    EXPECT_NE(o.out.find("largest model apex"), std::string::npos) << o.out;
    for (const char* table : {"scenes.csv", "cases.csv", "checks.csv"})
        EXPECT_TRUE(std::filesystem::exists(out / "random" / table)) << table;
    // The drawn tables are ordinary tables: one case validates again by its name.
    const test::Outcome again = test::run_command(tramp + "validate --cases '" + (out / "random").string() +
                                                      "' --case random_s1_2 --out '" + out.string() + "'",
                                                  dir.path());
    EXPECT_EQ(again.status, 0) << again.out << again.err;
    EXPECT_NE(again.out.find("PASS  random_s1_2"), std::string::npos) << again.out;
}

}  // namespace
}  // namespace tramp
