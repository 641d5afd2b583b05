#include "exact/equilibrium.hpp"
#include "model/model_engine.hpp"
#include "runs/relaxation.hpp"
#include "runs/static_problem.hpp"
#include "tests/support/test_scenes.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace tramp {
namespace {

// Symplectic Euler under constant gravity: v_k = −g·dt·k, z_k = z0 − g·dt²·k(k+1)/2 exactly,
// up to the rounding of k additions (relative 1e-15 per step on numbers of order z0).
void expect_discrete_free_fall(const Scene& s, double dt, int steps) {
    ModelEngine engine(s, test::run_with_dt(dt));
    const double z0 = s.ball->position.z(), g = s.gravity;
    for (int k = 1; k <= steps; ++k) {
        engine.step();
        const double expected = z0 - g * dt * dt * k * (k + 1) / 2.0;
        ASSERT_NEAR(engine.state().ball_position.z(), expected, 1e-15 * k * (std::abs(z0) + std::abs(expected)))
            << "step " << k;
        ASSERT_EQ(engine.state().ball_position.x(), s.ball->position.x());
    }
}

TEST(Dynamics, FreeFallFollowsTheDiscreteClosedForm) {
    Scene s = test::seed_scene(true);
    s.ball->position = Vec3(0.2, 0.1, 40);  // 2000 steps fall 19.6 m: never near the net
    expect_discrete_free_fall(s, 1e-3, 2000);
}

TEST(Dynamics, FreeFallIsTheSameWithFourTrampolinesFarAway) {
    // The seed listing integrated the ball once per trampoline: gravity acted four times.
    Scene s = test::seed_scene(true);
    s.trampolines.clear();
    for (double y : {-60.0, -30.0, 30.0, 60.0}) {
        TrampolineSpec t;
        t.translation = Vec3(0, y, 0);
        t.theta_x = y / 100;
        s.trampolines.push_back(t);
    }
    s.ball->position = Vec3(0, 0, 7);
    expect_discrete_free_fall(s, 1e-3, 2000);
}

TEST(Dynamics, HeldBallStaysUntilReleaseThenStartsWithItsVelocity) {
    Scene s = test::seed_scene(true);
    s.ball->position = Vec3(0, 0, 30);
    s.ball->release_time = 0.1;
    s.ball->velocity = Vec3(1, 0, 2);
    ModelEngine engine(s, test::run_with_dt(1e-3));
    for (int k = 0; k < 100; ++k) {
        engine.step();
        ASSERT_EQ(engine.state().ball_position, s.ball->position) << "moved at step " << k;
    }
    engine.step();  // the step starting at t = 0.1 is free: v = v0 − g·dt, x += dt·v
    EXPECT_NEAR(engine.state().ball_velocity.z(), 2 - 9.8e-3, 1e-15);
    EXPECT_NEAR(engine.state().ball_position.x(), 1e-3, 1e-18);
}

TEST(Dynamics, FixedNodesNeverMove) {
    Scene s = test::seed_scene(true);
    s.ball->position = Vec3(2.5, 2.5, 3);  // lands on the boundary corner region
    ModelEngine engine(s, test::run_with_dt(1e-3));
    const State start = engine.state();
    for (int k = 0; k < 2000; ++k) engine.step();
    const auto& t = s.trampolines[0];
    for (int iy = 0; iy < t.n; ++iy)
        for (int ix = 0; ix < t.n; ++ix)
            if (t.is_boundary(ix, iy)) {
                ASSERT_EQ(engine.state().position.at(ix + t.n * iy), start.position.at(ix + t.n * iy));
            }
}

TEST(Dynamics, RelaxedZeroRestLengthSagEqualsTheLinearSolve) {
    // Relaxation stops when every speed is below 1e-9 m/s one step after a velocity reset, so the
    // force left on a node is below m·1e-9/dt = 1e-7 N; over the net's softest stiffness (tens of
    // N/m) that leaves at most ~1e-8 m.
    const Scene rest = rest_problem(test::seed_scene(false));
    const EquilibriumResult exact = solve_equilibrium(rest);
    ASSERT_TRUE(exact.converged) << exact.failure;
    ModelEngine engine(rest, test::run_with_dt(1e-3));
    const RelaxationResult relaxed = relax(engine, 1'000'000);
    ASSERT_TRUE(relaxed.converged);
    EXPECT_NEAR(measure_static(rest, engine.state()).sag, measure_static(rest, exact.state).sag, 1e-8);
    for (int i = 0; i < 49; ++i) ASSERT_NEAR(engine.state().position.z[i], exact.state.position.z[i], 1e-8);
}

TEST(Dynamics, RelaxedLoadedAndSlackEquilibriaEqualNewton) {
    // Same bound as above; the ball adds k_c = 1e5 N/m contacts, which only stiffen the problem.
    Scene s = test::seed_scene(true);
    s.trampolines[0].rest_length = 0.5;  // nonlinear net
    for (const Scene& problem : {rest_problem(s), *loaded_problem(s)}) {
        const EquilibriumResult exact = solve_equilibrium(problem);
        ASSERT_TRUE(exact.converged) << exact.failure;
        ModelEngine engine(problem, test::run_with_dt(1e-3));
        ASSERT_TRUE(relax(engine, 1'000'000).converged);
        const StaticMeasures a = measure_static(problem, engine.state()), b = measure_static(problem, exact.state);
        EXPECT_NEAR(a.sag, b.sag, 1e-8);
        EXPECT_NEAR(a.ball_height, b.ball_height, 1e-8);
    }
}

}  // namespace
}  // namespace tramp
