// Modal coordinates and back: a shaken net's state is rebuilt to round-off.
#include "modal/modal_net.hpp"

#include <gtest/gtest.h>

#include <random>

namespace tramp {
namespace {

TEST(ModalNet, TheStateRoundTripsThroughModalCoordinates) {
    TrampolineSpec t;
    t.n = 6;
    t.damping = 0;
    t.theta_x = 0.3;
    Scene s;
    s.trampolines = {t, t};
    s.trampolines[1].translation = Vec3(0, 0, -4);
    State state = initial_state(s);
    std::mt19937 random(7);
    std::uniform_real_distribution<double> uniform(-0.1, 0.1);
    for (int i = 0; i < state.position.size(); ++i) {
        state.position.set(i, state.position.at(i) + Vec3(uniform(random), uniform(random), uniform(random)));
        state.velocity.set(i, Vec3(uniform(random), uniform(random), uniform(random)));
    }
    const std::vector<ModalCoordinates> nets = modal_coordinates(s, state);
    ASSERT_EQ(nets.size(), 2u);
    State rebuilt = initial_state(s);
    write_nodes(nets, rebuilt);
    for (int i = 0; i < state.position.size(); ++i) {
        const int local = i % t.node_count();
        if (t.is_boundary(local % t.n, local / t.n)) continue;  // fixed nodes are not written
        // Positions of a few m through an orthonormal 16 × 16 basis: a few ulps.
        EXPECT_LT((rebuilt.position.at(i) - state.position.at(i)).norm(), 1e-14) << i;
        EXPECT_LT((rebuilt.velocity.at(i) - state.velocity.at(i)).norm(), 1e-14) << i;
    }
}

}  // namespace
}  // namespace tramp
