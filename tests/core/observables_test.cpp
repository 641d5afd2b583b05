// core/observables.hpp's probe of a free net: a node off every axis of symmetry, along the normal.
#include "core/observables.hpp"

#include <gtest/gtest.h>

namespace tramp {
namespace {

TEST(Observables, TheProbeIsOffEveryAxisOfSymmetryOfTheSquare) {
    for (int n = 6; n <= 12; ++n) {
        Scene s;
        TrampolineSpec t;
        t.n = n;
        s.trampolines = {t};
        const int node = probe_node(s);
        ASSERT_GE(node, 0) << n;
        const int ix = node % n, iy = node / n,
                  mid2 = n - 1;  // axes: 2·ix = n − 1, 2·iy = n − 1, ix = iy, ix + iy = n − 1
        EXPECT_FALSE(t.is_boundary(ix, iy)) << n;
        EXPECT_NE(2 * ix, mid2) << n;
        EXPECT_NE(2 * iy, mid2) << n;
        EXPECT_NE(ix, iy) << n;
        EXPECT_NE(ix + iy, mid2) << n;
    }
}

TEST(Observables, NoProbeWithABallOrOnANetWhoseFreeNodesAllLieOnAnAxis) {
    Scene s;
    s.trampolines = {TrampolineSpec{}};
    s.ball = BallSpec{};
    EXPECT_EQ(probe_node(s), -1);
    s.ball.reset();
    s.trampolines[0].n = 5;
    EXPECT_EQ(probe_node(s), -1);
    EXPECT_TRUE(std::isnan(probe_displacement(s, initial_state(s))));
}

TEST(Observables, TheProbeMovesAlongTheRotatedNormal) {
    Scene s;
    TrampolineSpec t;
    t.theta_x = 0.7;
    t.translation = Vec3(1, 2, 3);
    s.trampolines = {t};
    State state = initial_state(s);
    const int node = probe_node(s);
    EXPECT_EQ(probe_displacement(s, state), 0.0);
    state.position.set(node, state.position.at(node) + 0.25 * t.normal() + Vec3(0.5, 0, 0));  // x is in-plane
    EXPECT_NEAR(probe_displacement(s, state), 0.25, 1e-15);
}

}  // namespace
}  // namespace tramp
