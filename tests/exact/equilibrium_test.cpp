#include "exact/equilibrium.hpp"

#include "model/forces.hpp"
#include "runs/static_problem.hpp"
#include "tests/support/test_scenes.hpp"

#include <gtest/gtest.h>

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

TEST(Equilibrium, ResidualIsBelowTheSpecTolerance) {
    // The solver's own residual claim checked against an independent force evaluation.
    for (const double rest_length : {0.0, 0.5}) {
        Scene s = test::seed_scene(true);
        s.trampolines[0].rest_length = rest_length;
        for (const Scene& problem : {rest_problem(s), *loaded_problem(s)}) {
            const EquilibriumResult r = solve_equilibrium(problem);
            ASSERT_TRUE(r.converged) << r.failure;
            const ForceModel model(problem);
            Forces f;
            model.evaluate(r.state, f);  // velocities are zero: no dashpot force
            double worst = f.ball.cwiseAbs().maxCoeff();
            for (int i = 0; i < f.node.size(); ++i)
                if (model.inverse_mass()[i] > 0) worst = std::max(worst, f.node.at(i).cwiseAbs().maxCoeff());
            EXPECT_LT(worst, 1e-10) << "rest_length " << rest_length;
        }
    }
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
