#include "model/forces.hpp"

#include "core/observables.hpp"
#include "model/model_engine.hpp"
#include "tests/support/test_scenes.hpp"

#include <gtest/gtest.h>

namespace tramp {
namespace {

double largest_component(const Forces& f) {
    return std::max({f.node.x.abs().maxCoeff(), f.node.y.abs().maxCoeff(), f.node.z.abs().maxCoeff()});
}

TEST(Forces, InternalForcesSumToZero) {
    // Links and contact act in equal and opposite pairs, so without gravity the forces on all
    // nodes (fixed ones included) and the ball cancel to round-off of the largest force.
    Scene s = test::seed_scene(true);
    s.gravity = 0;
    s.trampolines[0].rest_length = 0.4;
    s.ball->position = Vec3(0.3, -0.2, 1.2);  // well inside the net's reach: many contacts
    const ForceModel model(s);
    const State state = test::shaken_state(s, 7, 0.3);
    Forces f;
    model.evaluate(state, f);
    ASSERT_GT(f.contact_nodes, 3);
    const Vec3 total = Vec3(f.node.x.sum(), f.node.y.sum(), f.node.z.sum()) + f.ball;
    EXPECT_LT(total.norm(), 1e-12 * largest_component(f) * f.node.size());
}

TEST(Forces, OneLinkTensionIsSpringPlusDashpotAlongTheLink) {
    // n = 3 with only the centre node free; move it and check the force from its four links
    // against T = k·(L − L0) + c·dL/dt summed by hand.
    TrampolineSpec t;
    t.n = 3;
    t.stiffness = 300;
    t.damping = 7;
    t.rest_length = 0.6;
    Scene s;
    s.trampolines = {t};
    s.gravity = 0;
    State state = initial_state(s);
    const Vec3 centre(0.1, -0.05, 0.2), velocity(0.3, 0.5, -0.7);
    state.position.set(4, centre);
    state.velocity.set(4, velocity);
    Vec3 expected = Vec3::Zero();
    for (int neighbour : {1, 3, 5, 7}) {
        const Vec3 d = state.position.at(neighbour) - centre;  // towards the fixed neighbour
        const double length = d.norm();
        const double rate = d.dot(-velocity) / length;  // dL/dt, the neighbour is at rest
        expected += (t.stiffness * (length - t.rest_length) + t.damping * rate) * d / length;
    }
    const ForceModel model(s);
    Forces f;
    model.evaluate(state, f);
    EXPECT_TRUE(f.node.at(4).isApprox(expected, 1e-13));
}

TEST(Forces, ContactPushesNodesOutAndCountsTheRadiusItself) {
    TrampolineSpec t;
    t.n = 3;
    Scene s;
    s.trampolines = {t};
    s.gravity = 0;
    s.trampolines[0].stiffness = 0;
    s.trampolines[0].damping = 0;
    BallSpec ball;
    ball.radius = 1.0;
    ball.contact_stiffness = 1000;
    ball.position = Vec3(0, 0, 0.6);  // centre node 0.6 below the centre: 0.4 deep
    s.ball = ball;
    const ForceModel model(s);
    State state = initial_state(s);
    state.ball_position = ball.position;
    Forces f;
    model.evaluate(state, f);
    EXPECT_EQ(f.contact_nodes, 1);
    EXPECT_TRUE(f.node.at(4).isApprox(Vec3(0, 0, -1000 * 0.4), 1e-12));
    EXPECT_TRUE(f.ball.isApprox(Vec3(0, 0, 1000 * 0.4), 1e-12));
    // |X − C| = r exactly is in contact (the spec's ≤), with zero force; just beyond is not.
    state.ball_position = Vec3(0, 0, 1.0);
    model.evaluate(state, f);
    EXPECT_EQ(f.contact_nodes, 1);
    EXPECT_EQ(f.node.at(4).norm(), 0.0);
    state.ball_position = Vec3(0, 0, std::nextafter(1.0, 2.0));
    model.evaluate(state, f);
    EXPECT_EQ(f.contact_nodes, 0);
}

TEST(Forces, ContactWindowFindsExactlyTheNodesBruteForceFinds) {
    // The model searches only a window of the grid; any node it missed or added would make the
    // two counts differ. Rotated, translated nets shaken by up to 0.8 spacing, balls all around.
    Scene s;
    TrampolineSpec a;
    a.theta_x = 0.7;
    a.translation = Vec3(0.5, 1, -1);
    TrampolineSpec b;
    b.n = 9;
    b.spacing = 0.6;
    b.theta_x = -1.2;
    b.translation = Vec3(-1, -2, 1);
    s.trampolines = {a, b};
    s.ball = BallSpec{};
    s.ball->radius = 0.9;
    const ModelEngine engine(s, RunSettings{});
    const ForceModel& model = engine.force_model();
    std::mt19937 random(11);
    std::uniform_real_distribution<double> where(-5, 5);
    int with_contact = 0;
    for (int trial = 0; trial < 400; ++trial) {
        State state = test::shaken_state(s, 100 + trial, 0.8 * 0.6);
        state.ball_position = Vec3(where(random), where(random), where(random));
        Forces f;
        model.count_contacts(state, f);
        const ContactCount brute = count_contacts(s, state);
        ASSERT_EQ(f.contact_nodes, brute.nodes) << "trial " << trial;
        ASSERT_EQ(f.first_trampoline, brute.first_trampoline) << "trial " << trial;
        with_contact += brute.nodes > 0;
    }
    EXPECT_GT(with_contact, 40);  // the trials did exercise contact
}

TEST(Forces, NoBallMeansNoContactTerm) {
    const ForceModel without(test::seed_scene(false));
    const ForceModel with(test::seed_scene(true));
    const auto names = without.term_names();
    EXPECT_EQ(std::count(names.begin(), names.end(), "contact"), 0);
    const auto with_names = with.term_names();
    EXPECT_EQ(std::count(with_names.begin(), with_names.end(), "contact"), 1);
}

}  // namespace
}  // namespace tramp
