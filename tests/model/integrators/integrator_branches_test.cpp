// Branches of the integrators that the order and energy tests do not reach: implicit_euler's
// block solve for rest length > 0, and contact_substep's subcycling while the ball is in reach.
#include "model/forces.hpp"
#include "model/integrators/contact_substep.hpp"
#include "model/integrators/implicit_euler.hpp"
#include "model/integrators/velocity_verlet.hpp"
#include "tests/support/test_scenes.hpp"

#include <Eigen/Dense>
#include <gtest/gtest.h>

namespace tramp {
namespace {

// One free node (3×3 net) with rest length > 0 and no dashpot, moved off its flat position.
Scene one_free_node() {
    Scene s;
    TrampolineSpec t;
    t.n = 3;
    t.rest_length = 0.6;
    t.damping = 0;
    s.trampolines = {t};
    return s;
}

TEST(ImplicitEulerRestLength, StepSolvesTheLinearisedBackwardEulerSystem) {
    const Scene s = one_free_node();
    const ForceModel model(s);
    State state = initial_state(s);
    const int centre = 4;
    state.position.set(centre, state.position.at(centre) + Vec3(0.2, -0.1, -0.3));
    state.velocity.set(centre, Vec3(0.5, 0.2, -1.0));
    const double dt = 0.01, m = s.trampolines[0].node_mass;

    // Expected, derived independently of the integrator: K = −∂F/∂x at the centre node by central
    // differences of the model's force, then (m·I + dt²·K)·v' = m·v + dt·F.
    auto force_at = [&](const Vec3& x) {
        State probe = state;
        probe.position.set(centre, x);
        Forces f;
        model.evaluate(probe, f);
        return f.node.at(centre);
    };
    const Vec3 x0 = state.position.at(centre);
    Eigen::Matrix3d k;
    const double h = 1e-6;  // m: central differences err by O(h²·F''') ≈ 1e-10 here
    for (int axis = 0; axis < 3; ++axis) {
        const Vec3 e = h * Vec3::Unit(axis);
        k.col(axis) = -(force_at(x0 + e) - force_at(x0 - e)) / (2 * h);
    }
    const Vec3 v_expected =
        (m * Eigen::Matrix3d::Identity() + dt * dt * k).lu().solve(m * state.velocity.at(centre) + dt * force_at(x0));

    ImplicitEuler implicit;
    implicit.step(model, 0.0, state, dt);
    // The difference quotient's round-off, ~1e-16·F/h ≈ 1e-9 N/m in K, moves v' by dt²·1e-9·|v|/m,
    // far below 1e-9 m/s; 1e-9 still fails for a tangent with a wrong term (of order k·dt²/m ≈ 0.5).
    EXPECT_NEAR((state.velocity.at(centre) - v_expected).norm(), 0.0, 1e-9);
    EXPECT_NEAR((state.position.at(centre) - (x0 + dt * v_expected)).norm(), 0.0, 1e-11);
}

// The seed net and ball, the ball 1 cm into the centre node and moving down.
State pressed_ball(const Scene& s) {
    State state = initial_state(s);
    state.ball_position = Vec3(0, 0, s.ball->radius - 0.01);
    state.ball_velocity = Vec3(0, 0, -2);
    return state;
}

TEST(ContactSubstep, InReachOfContactOneStepIsSubstepsVelocityVerletSteps) {
    const Scene s = test::seed_scene(true);
    const ForceModel model(s);
    const double dt = 1e-3;
    const int count = ContactSubstep::substeps(s, dt);
    ASSERT_GT(count, 1);  // seed: ω_c·dt ≈ 1.05 → 11 substeps of ω_c·dt ≤ 0.1
    State substepped = pressed_ball(s), by_hand = substepped;
    Forces f;
    model.count_contacts(substepped, f);
    ASSERT_EQ(f.contact_nodes, 1);
    ContactSubstep scheme;
    scheme.step(model, model.ball_inverse_mass(), substepped, dt);
    VelocityVerlet verlet;
    for (int i = 0; i < count; ++i) verlet.step(model, model.ball_inverse_mass(), by_hand, dt / count);
    EXPECT_TRUE(substepped.ball_position == by_hand.ball_position);
    EXPECT_TRUE((substepped.position.z == by_hand.position.z).all());
    EXPECT_DOUBLE_EQ(substepped.time, dt);
}

TEST(ContactSubstep, FarFromEveryNodeOneStepIsOneVelocityVerletStep) {
    const Scene s = test::seed_scene(true);
    const ForceModel model(s);
    State far = initial_state(s), by_hand = far;  // ball 5 m above the net, at rest
    ContactSubstep scheme;
    VelocityVerlet verlet;
    scheme.step(model, model.ball_inverse_mass(), far, 1e-3);
    verlet.step(model, model.ball_inverse_mass(), by_hand, 1e-3);
    EXPECT_TRUE(far.ball_position == by_hand.ball_position);
    EXPECT_TRUE(far.ball_velocity == by_hand.ball_velocity);
}

}  // namespace
}  // namespace tramp
