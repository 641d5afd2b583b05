// Engine `independent`'s static stages (independent/static_run.hpp) against equilibria solved here
// by hand, the honesty of the error it states, its problems' refusals and its cost rule.
#include "independent/static_problems.hpp"
#include "independent/static_relaxation.hpp"
#include "independent/static_run.hpp"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>

namespace tramp::independent {
namespace {

// A net of rest length 0 is linear: every link pulls with k·(X_j − X_i), so the free nodes' heights
// obey k·Σ_j (z_j − z_i) = m·g with z = 0 on the fixed boundary, a linear system solved here
// (Eigen's LU on the (n − 2)² free nodes), independent of the relaxation.
double linear_rest_sag(const TrampolineSpec& net, double gravity) {
    const int free = net.n - 2, count = free * free;
    Eigen::MatrixXd laplacian = Eigen::MatrixXd::Zero(count, count);
    for (int iy = 0; iy < free; ++iy)
        for (int ix = 0; ix < free; ++ix) {
            const int i = ix + free * iy;
            laplacian(i, i) = 4 * net.stiffness;
            if (ix > 0) laplacian(i, i - 1) = -net.stiffness;
            if (ix < free - 1) laplacian(i, i + 1) = -net.stiffness;
            if (iy > 0) laplacian(i, i - free) = -net.stiffness;
            if (iy < free - 1) laplacian(i, i + free) = -net.stiffness;
        }
    const Eigen::VectorXd weight = Eigen::VectorXd::Constant(count, -net.node_mass * gravity);
    return laplacian.lu().solve(weight).minCoeff();
}

const OwnMeasure& measure(const OwnStaticStage& stage, const std::string& name) {
    for (const OwnMeasure& m : stage.measures)
        if (m.name == name) return m;
    ADD_FAILURE() << name << " not measured" << stage.failure << stage.note;
    static const OwnMeasure none{};
    return none;
}

Scene net_scene(TrampolineSpec net) {
    Scene scene;
    scene.trampolines = {net};
    return scene;
}

TEST(IndependentStatics, ALinearNetSagsAsItsLinearSolveSays) {
    TrampolineSpec seed, uneven;
    uneven.n = 10;
    uneven.spacing = 0.4;
    uneven.node_mass = 0.37;
    uneven.stiffness = 2300;
    uneven.translation = Vec3(1000, -20, 3);  // 1 km away: it rests as at the origin
    for (const TrampolineSpec& net : {seed, uneven}) {
        const OwnStaticStage rest = observe_static(net_scene(net), Stage::rest);
        ASSERT_TRUE(rest.failure.empty()) << rest.failure;
        const OwnMeasure& sag = measure(rest, "rest_sag");
        const double expected = linear_rest_sag(net, 9.8);
        // Its stated error bounds its distance from the solve (which is exact to round-off, 1e-17 m):
        // the honesty of the error.
        EXPECT_LE(std::abs(sag.value - expected), sag.error) << net.n << ": " << sag.value << " vs " << expected;
        EXPECT_LT(sag.error, 1e-9);  // a tenth of the 1e-8 m the static checks it twins allow
        EXPECT_GT(sag.error, 0) << "two residual targets a hundredfold apart give different states";
    }
}

// A light ball (0.03 kg, 2 N/m penalty) at rest in a cell of a heavy net (10 kg nodes, 5e4 N/m),
// whose round-off floor is below a tenth of its reported target: its weight is carried by the
// contacts, the net sags deeper than at rest, and a tenfold finer relaxation moves no value by more
// than the error stated.
TEST(IndependentStatics, TheLoadedProblemsErrorBoundsAFinerRelaxation) {
    TrampolineSpec heavy;
    heavy.node_mass = 10;
    heavy.stiffness = 5e4;
    heavy.damping = 50;
    Scene scene = net_scene(heavy);
    scene.ball = BallSpec{0.03, 1.5, Vec3(0, 0, 1.5), Vec3::Zero(), 0, 2};
    const OwnStaticStage loaded = observe_static(scene, Stage::loaded);
    ASSERT_TRUE(loaded.failure.empty()) << loaded.failure;
    std::string why;
    const Scene problem = *loaded_equilibrium_scene(scene, why);
    const RelaxationPlan plan = plan_relaxation(problem);
    const double finer_target = residual_targets(plan).reported / 10;
    ASSERT_GT(finer_target * plan.force_scale, plan.residual_floor);
    const Relaxed finer = relax(problem, {finer_target});
    ASSERT_TRUE(finer.failure.empty()) << finer.failure;
    const int ball = StateLayout{49}.ball_offset();
    const OwnMeasure& height = measure(loaded, "ball_rest_z");
    EXPECT_LE(std::abs(finer.states.back()[ball + 2] - height.value), height.error);
    EXPECT_LT(measure(loaded, "loaded_sag").value, observe_static(scene, Stage::rest).measures.front().value);
    EXPECT_LE(largest_residual(problem, finer.states.back()), finer_target * plan.force_scale);
}

// A stiff contact (the seed's ball on 1e6 N/m) raises its targets to the round-off floor, a
// hundredfold apart, and still settles.
TEST(IndependentStatics, AStiffContactSettlesToItsRoundOffFloor) {
    Scene scene = net_scene(TrampolineSpec{});
    scene.ball = BallSpec{};
    scene.ball->contact_stiffness = 1e6;
    std::string why;
    const RelaxationPlan plan = plan_relaxation(*loaded_equilibrium_scene(scene, why));
    const ResidualTargets targets = residual_targets(plan);
    EXPECT_GT(targets.reported, kReportedResidual);
    EXPECT_DOUBLE_EQ(targets.error, 100 * targets.reported);
    const OwnStaticStage loaded = observe_static(scene, Stage::loaded);
    EXPECT_TRUE(loaded.failure.empty()) << loaded.failure;
    EXPECT_LT(measure(loaded, "ball_rest_z").error, 1e-9);  // a tenth of the checks' 1e-8 m
}

TEST(IndependentStatics, ABallThroughACellOrOnATiltedNetHasNoLoadedProblem) {
    Scene scene = net_scene(TrampolineSpec{});
    scene.ball = BallSpec{};
    scene.ball->radius = 0.7;  // ≤ a/√2 = 0.707 m
    EXPECT_EQ(observe_static(scene, Stage::loaded).note, "not defined: the ball fits through a cell");
    scene.ball->radius = 2;
    scene.trampolines[0].theta_x = 0.1;
    EXPECT_NE(observe_static(scene, Stage::loaded).note.find("not flat"), std::string::npos);
    scene.ball.reset();
    EXPECT_EQ(observe_static(scene, Stage::loaded).note, "not defined: the case has no ball");
}

// Odd n: the ball starts over the cell at (+a/2, +a/2) from the centre, touching its four corners.
TEST(IndependentStatics, TheLoadedBallStartsOnTheFourCornersOfItsCell) {
    Scene scene = net_scene(TrampolineSpec{});
    scene.ball = BallSpec{};
    std::string why;
    const Vec3 start = loaded_equilibrium_scene(scene, why)->ball->position;
    EXPECT_DOUBLE_EQ(start.x(), 0.5);
    EXPECT_DOUBLE_EQ(start.y(), 0.5);
    EXPECT_DOUBLE_EQ(start.z(), std::sqrt(4 - 0.5));
    scene.trampolines[0].n = 8;
    EXPECT_DOUBLE_EQ(loaded_equilibrium_scene(scene, why)->ball->position.x(), 0);
}

// The fine net (201², 40401 nodes) is past the rule: refused before it runs, with the numbers.
TEST(IndependentStatics, AStageAboveItsCostRuleIsRefusedBeforeItRuns) {
    TrampolineSpec fine;
    fine.n = 201;
    fine.spacing = 0.03;
    fine.node_mass = 9e-5;
    fine.damping = 0.3;
    const std::string why = static_cost_refusal(net_scene(fine), Stage::rest);
    EXPECT_NE(why.find("node-steps"), std::string::npos) << why;
    const OwnStaticStage rest = observe_static(net_scene(fine), Stage::rest);
    EXPECT_TRUE(rest.measures.empty());
    EXPECT_EQ(rest.note, "not computed: " + why);
    EXPECT_TRUE(static_cost_refusal(net_scene(TrampolineSpec{}), Stage::rest).empty());
}

}  // namespace
}  // namespace tramp::independent
