// core/ball_reach.hpp: the rule the model's stability estimate and the modal engines' refusal
// share. A ball counts as reaching a net when its flight comes within its radius and the net's
// excursion bound of the flat plate, and only then.
#include "core/ball_reach.hpp"

#include <gtest/gtest.h>

namespace tramp {
namespace {

Scene seed_with_ball() {
    Scene s;
    s.trampolines.push_back(TrampolineSpec{});
    s.ball = BallSpec{};
    return s;
}

TEST(BallReach, AFallingBallReachesTheNetOnlyOnceItHasFallenFarEnough) {
    Scene s = seed_with_ball();
    EXPECT_TRUE(ball_can_reach_a_net(s, 3.0)) << "the seed ball lands near t = 1 s";
    s.ball->position.z() = 1000;  // falls 44 m in 3 s, 1100 m in 15 s
    EXPECT_FALSE(ball_can_reach_a_net(s, 3.0));
    EXPECT_TRUE(ball_can_reach_a_net(s, 15.0));
    s.ball->position.z() = 10;
    s.ball->release_time = 5;  // held past the run
    EXPECT_FALSE(ball_can_reach_a_net(s, 3.0));
    EXPECT_TRUE(ball_can_reach_a_net(s, 7.0));
    s.ball.reset();
    EXPECT_FALSE(ball_can_reach_a_net(s, 100.0)) << "no ball, no contact";
}

TEST(BallReach, ABallFallingBesideTheNetReachesItOnlyWithinItsRadiusOfTheEdge) {
    Scene s = seed_with_ball();
    s.ball->position.x() = 3 + 2 + 3;  // half width 3 m, radius 2 m: 3 m clear
    EXPECT_FALSE(ball_can_reach_a_net(s, 10.0));
    s.ball->position.x() = 3 + 2 - 0.1;
    EXPECT_TRUE(ball_can_reach_a_net(s, 10.0));
}

TEST(BallReach, TheDistanceToThePlateIsMeasuredFromItsSquare) {
    const TrampolineSpec t;  // 6 m square centred on the origin
    EXPECT_DOUBLE_EQ(distance_to_plate(t, Vec3(0, 0, 2)), 2.0);
    EXPECT_DOUBLE_EQ(distance_to_plate(t, Vec3(7, 0, 0)), 4.0);
    EXPECT_DOUBLE_EQ(distance_to_plate(t, Vec3(6, 7, 0)), 5.0);
}

TEST(BallReach, ANetWithoutStiffnessHasNoExcursionBound) {
    TrampolineSpec limp;
    limp.stiffness = 0;
    EXPECT_EQ(node_excursion_bound(limp, 9.8), INFINITY);
    EXPECT_GT(node_excursion_bound(TrampolineSpec{}, 9.8), 0.0);
}

}  // namespace
}  // namespace tramp
