// The checks validate makes by rule for `independent`'s static stages
// (docs/metrics.md#the-independent-statics): the twin of each static check against exact, and the
// agreement of `independent` with `exact` within both errors.
#include "validation/independent_static_checks.hpp"

#include "validation/independent_checks.hpp"

#include <gtest/gtest.h>

namespace tramp {
namespace {

CaseSpec loaded(const std::string& name, int n) {
    CaseSpec c;
    c.name = name;
    c.scene.trampolines = {TrampolineSpec{}};
    c.scene.trampolines[0].n = n;
    c.scene.ball = BallSpec{};
    c.run.duration = 0.1;
    c.engines = {"model", "exact"};
    return c;
}

// A row of checks.csv at `line` (a check made by rule has 0), against `reference`, of the model.
CheckSpec read_row(int line, const std::string& case_name, const std::string& metric, const std::string& reference) {
    return {case_name, metric, reference, "model", 1e-8, CheckKind::abs, line, std::nullopt};
}

TEST(IndependentStaticChecks, EveryStaticCheckAgainstExactHasItsTwinWhereIndependentSolvesIt) {
    CaseLibrary library;
    // The seed net relaxes within the static cost rule; a 201² net does not.
    library.cases = {loaded("seed", 7), loaded("fine", 201)};
    const std::vector<CheckSpec> read = {
        read_row(2, "seed", "loaded_sag", "exact"), read_row(3, "seed", "apex_1", "exact"),
        read_row(4, "seed", "rest_sag", "bullet"), read_row(5, "fine", "rest_sag", "exact")};
    const auto twins = independent_static_twins(read, library);
    ASSERT_EQ(twins.size(), 1u) << "one twin: the static check against exact of the case independent solves";
    EXPECT_EQ(twins[0].case_name, "seed");
    EXPECT_EQ(twins[0].metric, "loaded_sag");
    EXPECT_EQ(twins[0].reference, "independent");
    EXPECT_EQ(twins[0].candidate, "model");
    EXPECT_EQ(twins[0].tolerance, 1e-8);
    EXPECT_EQ(twins[0].kind, CheckKind::abs);
    EXPECT_EQ(twins[0].line, 0);
    const auto all = by_rule_in_case_order(read, twins, library);
    EXPECT_EQ(all.back().id(), twins[0].id()) << "after the rows read";
}

TEST(IndependentStaticChecks, IndependentAgreesWithExactWithinBothErrorsAndTheRoundOff) {
    CaseLibrary library;
    library.cases = {loaded("seed", 7)};
    EngineResult independent{}, exact{};
    independent.case_name = exact.case_name = "seed";
    independent.engine = "independent";
    exact.engine = "exact";
    independent.metrics = {{"loaded_sag", -0.0097}, {"ball_rest_z", 1.86}, {"rest_sag", -0.005}};
    independent.metric_errors = {{"loaded_sag", 2e-11}, {"ball_rest_z", 3e-11}, {"rest_sag", 1e-11}};
    exact.metrics = {{"loaded_sag", -0.0097}, {"ball_rest_z", 1.86}};  // its rest stage did not run
    const auto checks = static_agreement_checks({independent, exact}, library);
    ASSERT_EQ(checks.size(), 2u) << "a check on each static metric both give";
    EXPECT_EQ(checks[0].metric, "loaded_sag");
    EXPECT_EQ(checks[0].reference, "exact");
    EXPECT_EQ(checks[0].candidate, "independent");
    EXPECT_EQ(checks[0].kind, CheckKind::abs);
    // e_i, exact's tenth of it, and 16 ε of the positions' reach (3 m half width + 2 m radius).
    const double roundoff = static_roundoff(library.cases[0]);
    EXPECT_DOUBLE_EQ(roundoff, 16 * 0x1p-52 * 5);
    EXPECT_DOUBLE_EQ(checks[0].tolerance, 1.1 * 2e-11 + roundoff);
    EXPECT_DOUBLE_EQ(checks[1].tolerance, 1.1 * 3e-11 + roundoff);
}

}  // namespace
}  // namespace tramp
