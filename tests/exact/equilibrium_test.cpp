#include "exact/equilibrium.hpp"

#include "model/forces.hpp"
#include "runs/static_problem.hpp"
#include "tests/support/test_scenes.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace tramp {
namespace {

TEST(Equilibrium, OneFreeNodeSagsByWeightOverFourSprings) {
    // n = 3, rest length 0: the centre node hangs on four springs, k·4·w = m·g exactly.
    TrampolineSpec t;
    t.n = 3;
    Scene s;
    s.trampolines = {t};
    const EquilibriumResult r = solve_equilibrium(s);
    ASSERT_TRUE(r.converged) << r.failure;
    EXPECT_NEAR(measure_static(s, r.state).sag, -t.node_mass * s.gravity / (4 * t.stiffness), 1e-15);
}

// The largest force component left on any unknown, by the model's own force evaluation.
double largest_residual(const Scene& problem, const State& s) {
    const ForceModel model(problem);
    Forces f;
    model.evaluate(s, f);  // velocities are zero: no dashpot force
    double worst = problem.ball ? f.ball.cwiseAbs().maxCoeff() : 0.0;
    for (int i = 0; i < f.node.size(); ++i)
        if (model.inverse_mass()[i] > 0) worst = std::max(worst, f.node.at(i).cwiseAbs().maxCoeff());
    return worst;
}

TEST(Equilibrium, ResidualIsBelowTheToleranceOfTheForceScale) {
    // The solver's own residual claim checked against an independent force evaluation; the bound
    // is the documented one, relative_tolerance × the largest of a node's weight, the ball's weight
    // and a link's force in the flat net.
    for (const double rest_length : {0.0, 0.5}) {
        Scene s = test::seed_scene(true);
        s.trampolines[0].rest_length = rest_length;
        const TrampolineSpec& t = s.trampolines[0];
        const double force_scale = std::max(
            {t.node_mass * s.gravity, s.ball->mass * s.gravity, t.stiffness * std::abs(t.spacing - t.rest_length)});
        for (const Scene& problem : {rest_problem(s), *loaded_problem(s)}) {
            const EquilibriumResult r = solve_equilibrium(problem);
            ASSERT_TRUE(r.converged) << r.failure;
            const double scale = problem.ball
                ? force_scale
                : std::max(t.node_mass * s.gravity, t.stiffness * std::abs(t.spacing - t.rest_length));
            EXPECT_DOUBLE_EQ(r.tolerance, EquilibriumOptions{}.relative_tolerance * scale);
            EXPECT_LT(largest_residual(problem, r.state), r.tolerance) << "rest_length " << rest_length;
        }
    }
}

// The residual test and the unknowns are relative (displacements from the start, a tolerance of
// the force scale), so the seed net 1 km away along every axis rests as it does at the origin.
TEST(Equilibrium, ANetOneKilometreAwayRestsAsItDoesAtTheOrigin) {
    const Scene here = *loaded_problem(test::seed_scene(true));
    Scene far = test::seed_scene(true);
    far.trampolines[0].translation = Vec3(1000, -1000, 1000);
    far = *loaded_problem(far);
    const EquilibriumResult at_origin = solve_equilibrium(here), away = solve_equilibrium(far);
    ASSERT_TRUE(at_origin.converged) << at_origin.failure;
    ASSERT_TRUE(away.converged) << away.failure;
    // Positions 1 km away hold ~1.1e-13 m (an ulp of 1000): the sag (~1e-2 m) and the ball's
    // height (~2 m) keep about 1e-11 of themselves, the tolerance's 1e-10 ten times that.
    const StaticMeasures a = measure_static(here, at_origin.state), b = measure_static(far, away.state);
    EXPECT_NEAR(b.sag, a.sag, 1e-10 * std::abs(a.sag));
    EXPECT_NEAR(b.ball_height, a.ball_height, 1e-10 * std::abs(a.ball_height));
}

// A ball that starts above the net touches no node: its rows of the tangent stiffness are zero,
// which made Newton's step singular. The shifted step lowers it onto the net, to the equilibrium
// of the ball released touching the cell.
TEST(Equilibrium, ABallTouchingNoNodeAtTheStartFindsTheSameRest) {
    const Scene touching = *loaded_problem(test::seed_scene(true));
    Scene above = touching;
    above.ball->position.z() += 0.3;  // m: clear of every node, over the same cell
    const EquilibriumResult a = solve_equilibrium(touching), b = solve_equilibrium(above);
    ASSERT_TRUE(a.converged) << a.failure;
    ASSERT_TRUE(b.converged) << b.failure;
    // Both sit at the round-off floor of the same equilibrium: positions agree to ~1e-12 m.
    EXPECT_NEAR(measure_static(above, b.state).sag, measure_static(touching, a.state).sag, 1e-11);
    EXPECT_NEAR((b.state.ball_position - a.state.ball_position).norm(), 0.0, 1e-11);
}

// A ball released exactly over a node of a flat, symmetric net stays on the symmetry axis, on that
// one node: a frictionless ball balanced on a point is unstable (it rolls off with any push), and
// exact refuses it, saying so, rather than report an equilibrium no engine keeps.
TEST(Equilibrium, ABallBalancedOnASingleNodeIsRefusedAsUnstable) {
    Scene s = *loaded_problem(test::seed_scene(true));
    s.ball->position = Vec3(0, 0, s.ball->radius);  // over the centre node of the odd net, touching it
    const EquilibriumResult r = solve_equilibrium(s);
    EXPECT_FALSE(r.converged);
    EXPECT_NE(r.failure.find("unstable"), std::string::npos) << r.failure;
    EXPECT_NE(r.failure.find("balanced on a single node"), std::string::npos) << r.failure;
    EXPECT_LT(largest_residual(s, r.state), r.tolerance);  // it is an equilibrium, only not a stable one
}

TEST(Equilibrium, LoadedBallRestsInTheCellItStartsOver) {
    const Scene problem = *loaded_problem(test::seed_scene(true));
    const EquilibriumResult r = solve_equilibrium(problem);
    ASSERT_TRUE(r.converged);
    // Odd n: the cell at (+s/2, +s/2) from the centre. The net sags most at its centre, so the
    // ball settles a little towards it, inside the same cell and on its diagonal (the scene is
    // symmetric under x ↔ y).
    const Vec3 c = r.state.ball_position;
    EXPECT_GT(c.x(), 0.0);
    EXPECT_LT(c.x(), 0.5);
    EXPECT_NEAR(c.x(), c.y(), 1e-9);
    EXPECT_LT(measure_static(problem, r.state).sag,
              measure_static(rest_problem(problem), solve_equilibrium(rest_problem(problem)).state).sag);
}

TEST(Equilibrium, NoLoadedProblemWithoutABallOrOnATiltedNet) {
    std::string why;
    EXPECT_FALSE(loaded_problem(test::seed_scene(false), &why));
    EXPECT_NE(why.find("no ball"), std::string::npos);
    Scene tilted = test::seed_scene(true);
    tilted.trampolines[0].theta_x = 0.2;
    EXPECT_FALSE(loaded_problem(tilted, &why));
    EXPECT_NE(why.find("not flat"), std::string::npos);
}

TEST(Equilibrium, ANonConvergedSolveSaysSoAndReportsNoSuccess) {
    EquilibriumOptions options;
    options.max_iterations = 1;  // the loaded problem needs several Newton steps
    const EquilibriumResult r = solve_equilibrium(*loaded_problem(test::seed_scene(true)), options);
    EXPECT_FALSE(r.converged);
    EXPECT_FALSE(r.failure.empty());
}

}  // namespace
}  // namespace tramp
