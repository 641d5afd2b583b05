// Who disagrees with whom (validation/consensus.hpp, docs/metrics.md#diagnosis), on checks built
// by hand: a planted engine, a defect in the model's code shared with the truth, no consensus.
#include "validation/consensus.hpp"

#include <gtest/gtest.h>

namespace tramp {
namespace {

using Names = std::vector<std::string>;

CheckResult judged(const std::string& reference, const std::string& candidate, double r, double c, double tolerance,
                   const std::string& metric = "apex_1") {
    CheckResult x;
    x.spec = {"seed_drop", metric, reference, candidate, tolerance, CheckKind::abs, 0, std::nullopt};
    x.reference_value = r;
    x.candidate_value = c;
    x.difference = std::abs(c - r);
    x.status = x.difference <= tolerance ? CheckStatus::pass : CheckStatus::fail;
    return x;
}

std::vector<const CheckResult*> pointers(const std::vector<CheckResult>& checks) {
    std::vector<const CheckResult*> p;
    for (const auto& c : checks) p.push_back(&c);
    return p;
}

TEST(Consensus, APlantedModelIsTheOddOneOut) {
    // Truth 5.0; bullet, exact and the baseline with it; the model 1% off.
    const std::vector<CheckResult> checks = {
        judged("converged", "model", 5.0, 5.05, 0.01),          judged("bullet", "model", 5.0, 5.05, 1e-9),
        judged("converged", "bullet", 5.0, 5.0, 0.01),          judged("baseline", "model", 5.0, 5.05, 1e-9),
        judged("exact", "model", 0.1, 0.101, 1e-6, "rest_sag"), judged("exact", "bullet", 0.1, 0.1, 1e-6, "rest_sag")};
    const Consensus c = find_consensus(pointers(checks), {"model"});
    EXPECT_EQ(c.suspect, Names({"model"}));
    EXPECT_EQ(c.agrees, Names({"converged", "bullet", "exact", "baseline"}));
    EXPECT_EQ(c.disagrees, Names({"converged", "bullet", "exact", "baseline"}));
}

TEST(Consensus, ADefectInTheModelsCodeMovesTheTruthWithIt) {
    // The truth moved with the model; bullet and mujoco agree through exact on the statics and, on
    // apex_1, through the truth they both fail against (within the two tolerances added).
    const std::vector<CheckResult> checks = {
        judged("converged", "model", 5.05, 5.05, 0.01),        judged("converged", "bullet", 5.05, 5.0, 0.01),
        judged("converged", "mujoco", 5.05, 5.002, 0.01),      judged("bullet", "model", 5.0, 5.05, 1e-9),
        judged("mujoco", "model", 5.002, 5.05, 0.01),          judged("exact", "bullet", 0.1, 0.1, 1e-6, "rest_sag"),
        judged("exact", "mujoco", 0.1, 0.1, 1e-6, "rest_sag"), judged("exact", "model", 0.1, 0.101, 1e-6, "rest_sag")};
    const Consensus c = find_consensus(pointers(checks), {});
    EXPECT_EQ(c.suspect, Names({"model", "converged"}));
    EXPECT_EQ(c.agrees, Names({"bullet", "mujoco", "exact"}));
}

TEST(Consensus, TwoEnginesAgainstEachOtherHaveNoConsensusUnlessOneWasPlanted) {
    const std::vector<CheckResult> checks = {judged("bullet", "model", 5.0, 5.05, 1e-9)};
    const Consensus none = find_consensus(pointers(checks), {});
    EXPECT_TRUE(none.suspect.empty());
    EXPECT_TRUE(none.agrees.empty());
    EXPECT_EQ(none.disagrees, Names({"model", "bullet"}));
    EXPECT_EQ(find_consensus(pointers(checks), {"bullet"}).suspect, Names({"bullet"}));
}

TEST(Consensus, SourcesNoCheckSetsApartOutweighTheOneEachFailedAgainst) {
    // exact fails the model on the sag, bullet on the bounce; exact and bullet share no metric, so
    // agreement cannot join them, but nothing sets them apart either.
    const std::vector<CheckResult> checks = {judged("bullet", "model", 5.0, 5.05, 1e-9),
                                             judged("exact", "model", 0.1, 0.101, 1e-6, "rest_sag")};
    const Consensus c = find_consensus(pointers(checks), {});
    EXPECT_EQ(c.suspect, Names({"model"}));
    EXPECT_EQ(c.agrees, Names({"bullet", "exact"}));
}

TEST(Consensus, ASourceWithinItsToleranceOfBothSidesIsNoWitness) {
    // Bullet 1e-5 off the model at round-off; the truth and independent hold the model to its step
    // error (1e-4), so each is within it of both, disagrees with none and cannot say which moved.
    // Counted, the truth (the model's code) would join bullet's side through the model and lend it
    // the model's code: the odd one out would be whichever engine the truth's lineage is not.
    const std::vector<CheckResult> checks = {
        judged("bullet", "model", 1.0, 1.00001, 1e-9), judged("converged", "model", 1.0, 1.00001, 1e-4),
        judged("independent", "model", 1.0, 1.00001, 1e-4), judged("converged", "independent", 1.0, 1.0, 1e-8)};
    const Consensus none = find_consensus(pointers(checks), {});
    EXPECT_TRUE(none.suspect.empty());
    EXPECT_EQ(none.disagrees, Names({"model", "bullet"}));
    EXPECT_EQ(find_consensus(pointers(checks), {"bullet"}).suspect, Names({"bullet"}));
    // Once independent resolves the difference (its tolerance below it), it is a witness.
    std::vector<CheckResult> resolved = checks;
    resolved[2] = judged("independent", "model", 1.0, 1.00001, 1e-6);
    EXPECT_EQ(find_consensus(pointers(resolved), {}).suspect, Names({"model"}));
    // A source related to one side alone, within a tolerance wider than the difference, takes no
    // side either: mujoco held to the truth at 1e-3 beside the model and its baseline at 1e-9.
    const std::vector<CheckResult> regression = {judged("baseline", "model", 1.0, 1.00001, 1e-9),
                                                 judged("converged", "model", 1.0, 1.00001, 1e-4),
                                                 judged("converged", "mujoco", 1.0, 1.0002, 1e-3)};
    EXPECT_TRUE(find_consensus(pointers(regression), {}).suspect.empty());
}

TEST(Consensus, AStudyAddsNoWeight) {
    // model and bullet_native against bullet: bullet_native's vote does not make {model, bullet_native}
    // outweigh bullet, so without a planted engine there is no consensus.
    const std::vector<CheckResult> checks = {judged("bullet", "model", 5.0, 5.05, 1e-9),
                                             judged("model", "bullet_native", 5.05, 5.05, 0.1)};
    EXPECT_TRUE(find_consensus(pointers(checks), {}).suspect.empty());
}

TEST(Consensus, ThroughAThirdSourceFartherThanBothTolerancesIsADisagreement) {
    // bullet 0.05 from the truth (tolerance 0.01) and mujoco on it: 0.05 > 0.01 + 0.01 apart.
    // exact agrees with mujoco on the statics alone, so it is no witness of the apex.
    const std::vector<CheckResult> checks = {judged("converged", "bullet", 5.0, 5.05, 0.01),
                                             judged("converged", "mujoco", 5.0, 5.0, 0.01),
                                             judged("exact", "mujoco", 0.1, 0.1, 1e-6, "rest_sag")};
    const Consensus c = find_consensus(pointers(checks), {});
    EXPECT_EQ(c.suspect, Names({"bullet"}));
    EXPECT_EQ(c.agrees, Names({"converged", "mujoco"}));
}

TEST(Consensus, ASourceThatAgreesOnOtherMetricsIsNoWitness) {
    // The model 1% off bullet on its bounce; exact agrees with the model on the statics, which the
    // defect did not move. Without exact's vote it is one engine against another: no consensus,
    // unless the model was planted.
    const std::vector<CheckResult> checks = {judged("bullet", "model", 5.0, 5.05, 1e-9),
                                             judged("exact", "model", 0.1, 0.1, 1e-6, "rest_sag")};
    EXPECT_TRUE(find_consensus(pointers(checks), {}).suspect.empty());
    const Consensus planted = find_consensus(pointers(checks), {"model"});
    EXPECT_EQ(planted.suspect, Names({"model"}));
    EXPECT_EQ(planted.agrees, Names({"bullet"}));
}

TEST(Consensus, AFailedStatedFigureSuspectsItsCandidate) {
    CheckResult bound = judged("0", "model", 0, 0.3, 0.2, "max_energy_gain");
    bound.spec.stated = 0.0;
    const std::vector<CheckResult> checks = {bound};
    EXPECT_EQ(find_consensus(pointers(checks), {}).suspect, Names({"model"}));
}

TEST(Consensus, ToleranceInTheMetricsUnit) {
    CheckResult rel = judged("converged", "model", 5.0, 5.0, 0.01);
    rel.spec.kind = CheckKind::rel;
    EXPECT_DOUBLE_EQ(*absolute_tolerance(rel), 0.05);
    rel.spec.kind = CheckKind::max;
    EXPECT_FALSE(absolute_tolerance(rel));
}

}  // namespace
}  // namespace tramp
