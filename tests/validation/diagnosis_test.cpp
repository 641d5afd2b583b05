// What broke, end to end (validation/diagnosis.hpp): defects planted with --set ENGINE:KEY*=FACTOR
// are found in the engine that has them and put down to the parameter they change.
#include "tables/diagnosis_table.hpp"
#include "validation/validation.hpp"

#include <gtest/gtest.h>

namespace tramp {
namespace {

const std::filesystem::path kCases = std::filesystem::path(TRAMP_SOURCE_DIR) / "cases";

Verdict validate(const std::string& name, const std::vector<std::string>& overrides,
                 std::vector<std::string> cases = {"seed_loaded"}) {
    ValidationOptions o;
    o.cases_dir = kCases;
    o.case_names = std::move(cases);
    o.overrides = overrides;
    o.jobs = 2;
    o.out = std::filesystem::temp_directory_path() / ("tramp_diagnosis_" + name);
    return run_validation(o);
}

TEST(Diagnosis, APassingValidationWritesTheHeaderAlone) {
    const Verdict v = validate("pass", {});
    ASSERT_TRUE(v.passed());
    EXPECT_TRUE(v.diagnosis.empty());
    EXPECT_TRUE(
        load_diagnosis(std::filesystem::temp_directory_path() / "tramp_diagnosis_pass" / "diagnosis.csv").empty());
}

TEST(Diagnosis, StifferModelLinksArePutDownToTheStiffness) {
    const Verdict v = validate("stiffness", {"model:stiffness*=1.01"});
    ASSERT_EQ(v.diagnosis.size(), 1u);
    const DiagnosisRow& row = v.diagnosis.front();
    EXPECT_EQ(row.suspect, std::vector<std::string>{"model"});
    EXPECT_EQ(row.parameter, "stiffness");
    // Within 10% of the planted change: the statics of seed_loaded are smooth in the stiffness.
    ASSERT_TRUE(row.factor);
    EXPECT_NEAR(*row.factor, 1.01, 0.001);
    EXPECT_GE(row.explained.value_or(0), kExplainedEnough);
    EXPECT_EQ(
        load_diagnosis(std::filesystem::temp_directory_path() / "tramp_diagnosis_stiffness" / "diagnosis.csv").size(),
        1u);
}

// Weaker dashpots change only the bounce. A ball 0.1% lighter takes seed_loaded's bounce back
// just as well, but moves the loaded sag that exact still agrees with by 1e3 of its tolerances:
// the held checks rule it out. A higher drop is a twin of the weaker dashpots in one bounce; the
// 61 × 61 net's bounces at dt 2e-4 tell them apart, and its damping, tried on seed_loaded,
// explains it too.
TEST(Diagnosis, WeakerDashpotsAreNotALighterBall) {
    const Verdict v = validate("damping", {"model:damping*=0.9"}, {"seed_loaded", "big_drop"});
    ASSERT_EQ(v.diagnosis.size(), 2u);
    for (const DiagnosisRow& row : v.diagnosis) {
        EXPECT_EQ(row.suspect, std::vector<std::string>{"model"}) << row.case_name;
        EXPECT_EQ(row.parameter, "damping") << row.case_name;
        ASSERT_TRUE(row.factor) << row.case_name;
        EXPECT_NEAR(*row.factor, 0.9, 0.01) << row.case_name;  // within 10% of the planted change of 0.1
        EXPECT_GE(row.explained.value_or(0), kExplainedEnough) << row.case_name;
    }
}

// At dt 1e-3 the off-centre drop is chaotic in the model from its second bounce, which the truth,
// at finer dts, still predicts: alone, its steady rows (the first bounce) name the stiffness.
TEST(Diagnosis, AChaoticBounceIsReadFromItsSteadyRows) {
    const Verdict v = validate("offcentre", {"model:stiffness*=1.01"}, {"seed_offcentre"});
    ASSERT_EQ(v.diagnosis.size(), 1u);
    const DiagnosisRow& row = v.diagnosis.front();
    EXPECT_EQ(row.parameter, "stiffness");
    ASSERT_TRUE(row.factor);
    EXPECT_NEAR(*row.factor, 1.01, 0.001);  // within 10% of the planted change of 0.01
    EXPECT_GE(row.explained.value_or(0), kExplainedEnough);
}

TEST(Diagnosis, AHeavierBallInBulletIsBulletsAlone) {
    const Verdict v = validate("bullet", {"bullet:ball_mass*=1.01"});
    ASSERT_EQ(v.diagnosis.size(), 1u);
    EXPECT_EQ(v.diagnosis.front().suspect, std::vector<std::string>{"bullet"});
    EXPECT_EQ(v.diagnosis.front().parameter, "ball_mass");
    EXPECT_NEAR(v.diagnosis.front().factor.value_or(0), 1.01, 0.001);
}

}  // namespace
}  // namespace tramp
