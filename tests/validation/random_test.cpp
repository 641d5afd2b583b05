// `tramp validate --random N --seed S`: scenes nobody tuned, every engine against the
// converged truth inside the horizon. CI runs this fixed seed; a failure names the drawn case
// (its name carries the seed) and can be rerun from OUT/random by name.
#include "runs/engine_factory.hpp"
#include "tables/csv.hpp"
#include "tests/support/process.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <string>

namespace tramp {
namespace {

TEST(RandomValidation, FixedSeedPassesAndAFailureCanBeRerunByName) {
    test::TempFolder dir;
    const auto out = dir.path() / "out";
    const std::string tramp = std::string("'") + TRAMP_EXE + "' ";
    const test::Outcome o =
        test::run_command(tramp + "validate --random 4 --seed 1 -j 2 --out '" + out.string() + "'", dir.path());
    EXPECT_EQ(o.status, 0) << o.out << o.err;
    EXPECT_NE(o.out.find("random seed 1: 4 scenes"), std::string::npos) << o.out;
    EXPECT_NE(o.out.find("largest model apex"), std::string::npos) << o.out;
    for (const char* table : {"scenes.csv", "cases.csv", "checks.csv", "limits.csv"})
        EXPECT_TRUE(std::filesystem::exists(out / "random" / table)) << table;
    // The judges' target: on scenes nobody tuned each judge converges to where the model converges
    // on apex_1 within 0.5%; the same law leaves only round-off and the engines' own
    // discretisation of it (1.6e-5 at most on these four scenes).
    const csv::Table limits = csv::read_file(out / "random" / "limits.csv");
    std::map<std::pair<std::string, std::string>, double> apex_1;  // (case, engine) → limit (m)
    for (const auto& row : limits.rows)
        if (row.cells[limits.column("metric")].text == "apex_1")
            apex_1[{row.cells[limits.column("case")].text, row.cells[limits.column("engine")].text}] =
                std::stod(row.cells[limits.column("limit")].text);
    int judged = 0;
    for (const auto& [key, limit] : apex_1) {
        if (key.second == "model") continue;
        const double model = apex_1.at({key.first, "model"});
        EXPECT_LE(std::abs(limit - model) / std::abs(model), 0.005) << key.first << " " << key.second;
        ++judged;
    }
    EXPECT_EQ(judged, 4 * (int(bullet_available()) + int(mujoco_available())))
        << "each judge built, on the four scenes";
    // The drawn tables are ordinary tables: one case validates again by its name.
    const test::Outcome again = test::run_command(
        tramp + "validate --cases '" + (out / "random").string() + "' --case random_s1_2 --out '" + out.string() + "'",
        dir.path());
    EXPECT_EQ(again.status, 0) << again.out << again.err;
    EXPECT_NE(again.out.find("PASS  random_s1_2"), std::string::npos) << again.out;
}

}  // namespace
}  // namespace tramp
