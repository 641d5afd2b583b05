// The least squares of the attribution (validation/attribution.hpp) and the parameters it varies
// (tables/physical_parameters.hpp), on numbers built by hand.
#include "validation/attribution.hpp"

#include "tables/csv.hpp"
#include "tables/physical_parameters.hpp"

#include <gtest/gtest.h>

#include <set>

namespace tramp {
namespace {

CheckResult failed(const std::string& metric, double r, double c, double tolerance) {
    CheckResult x;
    x.spec = {"seed_drop", metric, "bullet", "model", tolerance, CheckKind::abs, 0, std::nullopt};
    x.reference_value = r;
    x.candidate_value = c;
    x.difference = std::abs(c - r);
    x.status = CheckStatus::fail;
    return x;
}

TEST(Attribution, RowsAreScaledByTheTolerancesAndCountsAreLeftOut) {
    const std::vector<CheckResult> checks = {failed("apex_1", 5.0, 5.1, 0.01), failed("touch_1", 0, 1, 0),
                                             failed("contact_duration_1", 0.12, 0.125, 1e-9)};
    std::vector<const CheckResult*> p;
    for (const auto& c : checks) p.push_back(&c);
    const auto rows = discrepancies(p, {"model"}, 1e-3);
    ASSERT_EQ(rows.size(), 2u);  // touch_1 is a count
    EXPECT_NEAR(rows[0].scaled, 10, 1e-9);  // (5.1 − 5.0) / 0.01
    // A contact duration moves by whole steps: scaled by dt, not by its 1e-9.
    EXPECT_NEAR(rows[1].scaled, 5, 1e-9);
    EXPECT_EQ(discrepancies(p, {"bullet", "model"}, 1e-3).size(), 0u);  // no side outside the suspects
}

TEST(Attribution, ALinearResponseIsExplainedWhollyWithItsChange) {
    // Rows d = (2, −1); the parameter moves them by (−20, 10) per unit relative change: η = 0.1.
    const std::vector<Discrepancy> rows = {{"apex_1", 2, 1}, {"rest_sag", -1, 1}};
    const Metrics base = {{"apex_1", 1}, {"rest_sag", 1}};
    const Metrics changed = {{"apex_1", 1 - 20 * 1e-3}, {"rest_sag", 1 + 10 * 1e-3}};
    const auto f = fit(rows, base, changed, 1e-3);
    ASSERT_TRUE(f);
    EXPECT_NEAR(f->change, 0.1, 1e-9);
    EXPECT_NEAR(f->explained, 1, 1e-9);
    EXPECT_NEAR(factor_of(f->change), 1 / 1.1, 1e-12);
}

TEST(Attribution, AResponseAcrossTheDiscrepancyExplainsNothing) {
    // The parameter moves only rest_sag; the discrepancy is all in apex_1.
    const std::vector<Discrepancy> rows = {{"apex_1", 3, 1}, {"rest_sag", 0, 1}};
    const auto f = fit(rows, {{"apex_1", 1}, {"rest_sag", 1}}, {{"apex_1", 1}, {"rest_sag", 1.01}}, 1e-3);
    ASSERT_TRUE(f);
    EXPECT_NEAR(f->explained, 0, 1e-12);
    EXPECT_FALSE(fit(rows, {{"apex_1", 1}}, {{"apex_1", 1}}, 1e-3));  // a metric missing from a run
}

TEST(Attribution, AChangeThatMovesAHeldRowPastItsToleranceExplainsNothing) {
    // The failed apex is taken back wholly by η = 0.1; the parameter also moves the passing sag by
    // 40 per unit relative change, 4 tolerances at η = 0.1 (|0.5 + 4| > 1). A second parameter
    // that leaves the sag alone explains the apex the same and keeps it.
    const std::vector<Discrepancy> rows = {{"apex_1", 2, 1}};
    const std::vector<Discrepancy> held = {{"loaded_sag", 0.5, 1}};
    const Metrics base = {{"apex_1", 1}, {"loaded_sag", 1}};
    const Metrics moves_sag = {{"apex_1", 1 - 20 * 1e-3}, {"loaded_sag", 1 + 40 * 1e-3}};
    const Metrics keeps_sag = {{"apex_1", 1 - 20 * 1e-3}, {"loaded_sag", 1}};
    const auto breaking = fit(rows, held, base, moves_sag, 1e-3);
    const auto keeping = fit(rows, held, base, keeps_sag, 1e-3);
    ASSERT_TRUE(breaking && keeping);
    EXPECT_EQ(breaking->breaks, 1);
    EXPECT_EQ(breaking->explained, 0);
    EXPECT_NEAR(breaking->share, 1, 1e-9);
    EXPECT_EQ(keeping->breaks, 0);
    EXPECT_NEAR(keeping->explained, 1, 1e-9);
    EXPECT_TRUE(better(*keeping, *breaking));
}

TEST(Attribution, ARunReproducesWhatItTakesBackAtItsOwnChange) {
    // d = 2; the run at change 0.1 moves the row by −1.5 (of the −2 that would take it back): the
    // residual 0.5 leaves 1 − 0.5²/2² = 0.9375 of the discrepancy explained.
    const std::vector<Discrepancy> rows = {{"apex_1", 2, 1}};
    const auto r = reproduced(rows, {}, {{"apex_1", 1}}, {{"apex_1", 1 - 1.5}}, 0.1);
    ASSERT_TRUE(r);
    EXPECT_NEAR(r->explained, 1 - 0.25 / 4, 1e-12);
    EXPECT_EQ(r->change, 0.1);
}

TEST(Attribution, SmoothRowsAreTheStaticsWhenThereAreAny) {
    const std::vector<Discrepancy> rows = {{"apex_1", 1, 1}, {"rest_sag", 1, 1}, {"contact_duration_1", 1, 1}};
    ASSERT_EQ(smooth_rows(rows).size(), 1u);
    EXPECT_EQ(smooth_rows(rows).front().metric, "rest_sag");
    EXPECT_EQ(smooth_rows({rows[0], rows[2]}).front().metric, "apex_1");
}

TEST(Attribution, ARowTheNudgeMovesLikeTheStepIsChaoticAndLeftOut) {
    // Each row's scale is its tolerance (m). The small step (1e-3) moves rest_sag by 1e-3 m, so a
    // linear row moves by 1e-9 m under the nudge (1e-9): steady. apex_3 moves by 5 mm under the
    // step and by 2 mm under the nudge, 0.4 of the step's move (> 1e-3) and 2e3 tolerances (> 1e-3
    // of one): chaotic. apex_2 moves by 2e-9 m under the nudge, 2e-6 of the step's 1 mm, yet 2e3
    // times a linear response; that is still below 1e-3 of its 1e-5 m tolerance: steady.
    const std::vector<Discrepancy> rows = {{"rest_sag", 4, 1e-6}, {"apex_3", 7, 1e-6}, {"apex_2", 3, 1e-5}};
    const Metrics base = {{"rest_sag", 1}, {"apex_3", 2}, {"apex_2", 3}};
    const Metrics stepped = {{"rest_sag", 1 + 1e-3}, {"apex_3", 2 + 5e-3}, {"apex_2", 3 + 1e-3}};
    const Metrics nudged = {{"rest_sag", 1 + 1e-9}, {"apex_3", 2 + 2e-3}, {"apex_2", 3 + 2e-9}};
    const auto steady = steady_rows(rows, base, nudged, stepped);
    ASSERT_EQ(steady.size(), 2u);
    EXPECT_EQ(steady[0].metric, "rest_sag");
    EXPECT_EQ(steady[1].metric, "apex_2");
    // A row missing from a run cannot be judged steady; one the nudge leaves where it was is.
    const auto partial = steady_rows(rows, base, {{"apex_3", 2}}, stepped);
    ASSERT_EQ(partial.size(), 1u);
    EXPECT_EQ(partial[0].metric, "apex_3");
}

TEST(Attribution, ThePhysicalParametersAreTheNumericColumnsButFour) {
    // Every column of the project's tables that a case gives a number, less n, dt, duration and
    // release_time; the words (integrator, engines, tags, description) and the keys are not.
    std::set<std::string> columns;
    const auto cases = std::filesystem::path(TRAMP_SOURCE_DIR) / "cases";
    for (const char* table : {"scenes.csv", "cases.csv"})
        for (const auto& cell : csv::read_file(cases / table).header) columns.insert(cell.text);
    for (const char* not_physical : {"case", "scene", "integrator", "engines", "tags", "description", "n", "dt",
                                     "duration", "release_time", "threads", "tolerance"})
        columns.erase(not_physical);
    const auto& parameters = physical_parameters();
    EXPECT_EQ(std::set<std::string>(parameters.begin(), parameters.end()), columns);
}

TEST(Attribution, OnlyNonzeroParametersAreVaried) {
    const CaseLibrary library = load_cases(std::filesystem::path(TRAMP_SOURCE_DIR) / "cases", {}, {"seed_rest"});
    const auto keys = parameters_to_vary(library.cases.front());
    const std::set<std::string> varied(keys.begin(), keys.end());
    EXPECT_TRUE(varied.count("stiffness") && varied.count("node_mass") && varied.count("gravity"));
    EXPECT_FALSE(varied.count("ball_mass"));  // seed_rest has no ball
    EXPECT_FALSE(varied.count("rest_length") || varied.count("theta_x"));  // zero in the seed net
}

// The smoothness rule (attribution.hpp, smooth_along) on runs built by hand: a row d = −10
// tolerances; the small step moves it by +0.2 tolerances (a slope of 200 per unit change).
Discrepancy row_of(const std::string& metric) { return {metric, -10, 1, 0, 0, "model", "bullet"}; }
Metrics at(double value) { return {{"apex_1", value}}; }

TEST(Attribution, ARowOnTheSmallStepsLineAlongAChordIsSmooth) {
    const Metrics base = at(0), stepped = at(0.2), run = at(10.5);  // the line predicts 10 at η = 0.05
    const Chord chord{&stepped, &run, 0.05};
    EXPECT_EQ(linear_along(row_of("apex_1"), base, chord), std::optional<bool>(true));
    std::vector<Discrepancy> rough;
    EXPECT_EQ(smooth_along({row_of("apex_1")}, base, {chord}, &rough).size(), 1u);
    EXPECT_TRUE(rough.empty());
}

// A jump: the chord moves the row by 10 where the line predicts 2, off by more than a quarter.
TEST(Attribution, ARowOffTheLineAlongAChordIsSetApart) {
    const Metrics base = at(0), stepped = at(0.2), run = at(10);
    const Chord chord{&stepped, &run, 0.01};
    EXPECT_EQ(linear_along(row_of("apex_1"), base, chord), std::optional<bool>(false));
    std::vector<Discrepancy> rough;
    EXPECT_TRUE(smooth_along({row_of("apex_1")}, base, {chord}, &rough).empty());
    ASSERT_EQ(rough.size(), 1u);
    EXPECT_EQ(rough.front().metric, "apex_1");
}

// Off the line along one chord is enough: a smooth row is smooth along every chord.
TEST(Attribution, ARowOffTheLineAlongOneChordOfTwoIsSetApart) {
    const Metrics base = at(0), stepped = at(0.2), on = at(10.5), off = at(10);
    EXPECT_TRUE(
        smooth_along({row_of("apex_1")}, base, {{&stepped, &on, 0.05}, {&stepped, &off, 0.01}}, nullptr).empty());
}

// A chord tests nothing when it barely moves the row, lies within five small steps, or is longer
// than a tenth: the row is kept.
TEST(Attribution, AChordThatCannotTellTestsNothing) {
    const Metrics base = at(0), stepped = at(0.2), still = at(0.5), far = at(100);
    EXPECT_FALSE(linear_along(row_of("apex_1"), base, {&stepped, &still, 0.002}).has_value());
    EXPECT_FALSE(linear_along(row_of("apex_1"), base, {&stepped, &far, 0.004}).has_value());
    EXPECT_FALSE(linear_along(row_of("apex_1"), base, {&stepped, &far, 0.3}).has_value());
    EXPECT_EQ(smooth_along({row_of("apex_1")}, base, {{&stepped, &far, 0.3}}, nullptr).size(), 1u);
}

}  // namespace
}  // namespace tramp
