// tramp detect's search on a scene whose answer is known without the model: the seed net at rest
// with zero rest length is linear, K·x = f with K ∝ stiffness and f ∝ node_mass·gravity, so its sag
// s scales as node_mass·gravity/stiffness exactly. A relative change ε of gravity moves the sag by
// |s|·ε, of stiffness by |s|·ε/(1 + ε); the check `rest_sag exact → model` at 1e-8 m fails once that
// passes 1e-8 m, i.e. from ε* = 1e-8 / |s| (|s| = 5.0885e-3 m, exact's solve: ε* = 1.965e-6).
#include "validation/detect.hpp"

#include "tables/case_table.hpp"
#include "tests/support/test_folder.hpp"

#include <gtest/gtest.h>

#include <map>

namespace {

namespace fs = std::filesystem;
using tramp::DetectabilityRow;

constexpr double kSeedRestSag = 5.0884615e-3;  // m, |rest_sag| of the seed net (cases/baseline.csv, exact)
constexpr double kTolerance = 1e-8;  // m, the check's

class Detect : public ::testing::Test {
protected:
    void tables(const std::string& checks) {
        tramp::test::write_text(dir_ / "cases" / "scenes.csv", "scene\nseed\n");
        tramp::test::write_text(dir_ / "cases" / "cases.csv",
                                "case,scene,ball_mass,engines\nrest,seed,0,model;exact\n");
        tramp::test::write_text(dir_ / "cases" / "checks.csv",
                                "case,metric,reference,candidate,tolerance,kind\n" + checks);
    }
    tramp::Detection detect() {
        tramp::DetectOptions o;
        o.cases_dir = dir_ / "cases";
        o.out = dir_ / "out";
        return tramp::run_detect(o);
    }
    std::map<std::string, DetectabilityRow> by_parameter(const tramp::Detection& d) {
        std::map<std::string, DetectabilityRow> rows;
        for (const auto& r : d.rows) rows[r.parameter] = r;
        return rows;
    }
    tramp::test::TempFolder folder_;
    fs::path dir_ = folder_.path();
};

TEST_F(Detect, FindsTheSmallestCaughtChangeToAFactorTwo) {
    tables("rest,rest_sag,exact,model,1e-8,abs\n");
    const tramp::Detection d = detect();
    ASSERT_TRUE(d.unchanged_failure.empty()) << d.unchanged_failure;
    auto rows = by_parameter(d);
    ASSERT_EQ(rows.size(), tramp::physical_parameters().size()) << "one row per physical parameter";
    const double threshold = kTolerance / kSeedRestSag;
    // The search returns a change that fails, at most twice one that passes. The slack: the model's
    // relaxed sag differs from exact's by up to 1e-9 m (relaxation stops at 1e-9 m/s,
    // cases/README.md), a tenth of the tolerance, so the threshold moves by up to 10%.
    for (const std::string parameter : {"gravity", "node_mass", "stiffness"}) {
        SCOPED_TRACE(parameter);
        ASSERT_TRUE(rows[parameter].smallest_relative_change);
        EXPECT_GE(*rows[parameter].smallest_relative_change, 0.9 * threshold);
        EXPECT_LE(*rows[parameter].smallest_relative_change, 2 * 1.1 * threshold);
        EXPECT_EQ(rows[parameter].check, "rest/rest_sag/exact/model");
    }
    // A static sag does not depend on the dashpots, and a case without a ball keeps none.
    for (const std::string parameter : {"damping", "ball_mass", "ball_radius", "contact_stiffness"}) {
        SCOPED_TRACE(parameter);
        EXPECT_FALSE(rows[parameter].smallest_relative_change) << *rows[parameter].smallest_relative_change;
        EXPECT_EQ(rows[parameter].check, "");
    }
    EXPECT_EQ(tramp::read_detectability(dir_ / "out" / "detectability.csv").size(), rows.size())
        << "the table holds what run_detect returned";
}

// A suite that fails unchanged has no resolution to measure: the failure is named, no rows.
TEST_F(Detect, AFailingSuiteIsNamedAndMeasuresNothing) {
    tables("rest,rest_sag,exact,model,1e-8,abs\nrest,rest_sag,-1,model,0,abs\n");
    const tramp::Detection d = detect();
    EXPECT_EQ(d.unchanged_failure, "rest/rest_sag/-1/model");
    EXPECT_TRUE(d.rows.empty());
    EXPECT_TRUE(tramp::read_detectability(dir_ / "out" / "detectability.csv").empty());
}

}  // namespace
