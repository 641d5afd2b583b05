#include "core/observables.hpp"
#include "core/state.hpp"
#include "model/forces.hpp"
#include "tests/support/test_scenes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace tramp {
namespace {

TEST(Geometry, NodeIdsAndPlateCentringForAnySpacing) {
    TrampolineSpec t;
    t.n = 5;
    t.spacing = 0.5;
    t.translation = Vec3(1, 2, 3);
    Scene s;
    s.trampolines = {t};
    const NodeArrays p = flat_positions(s);
    // id = ix + n·iy, u = ix·spacing − h with h = spacing·(n−1)/2 = 1.
    EXPECT_EQ(p.at(0), Vec3(0, 1, 3));
    EXPECT_EQ(p.at(4), Vec3(2, 1, 3));
    EXPECT_EQ(p.at(5), Vec3(0, 1.5, 3));
    EXPECT_EQ(p.at(12), Vec3(1, 2, 3));  // the centre node sits on the translation
    EXPECT_EQ(p.at(24), Vec3(2, 3, 3));
}

TEST(Geometry, RotationIsRightHandedAboutX) {
    TrampolineSpec t;
    t.theta_x = std::numbers::pi / 2;
    // Rx(π/2)·(u, v, 0) = (u, 0, v): the +v edge goes up.
    const Vec3 top = t.flat_position(3, 6);
    EXPECT_NEAR(top.x(), 0, 1e-15);
    EXPECT_NEAR(top.y(), 0, 1e-15);
    EXPECT_NEAR(top.z(), 3, 1e-15);
    t.theta_x = 0.3;
    const Vec3 n = t.normal();
    EXPECT_NEAR(n.y(), -std::sin(0.3), 1e-15);
    EXPECT_NEAR(n.z(), std::cos(0.3), 1e-15);
    const Vec3 world = t.to_world(0.7, -1.1, 0.4);
    EXPECT_TRUE(t.to_local(world).isApprox(Vec3(0.7, -1.1, 0.4), 1e-15));
}

TEST(Geometry, LinkCountIs2nTimesNMinus1) {
    // With rest length 0 every link at the flat start holds ½·k·spacing², so the spring energy
    // counts the links; a wrap-around link between rows would be far longer and show up.
    for (int n : {3, 4, 7, 10}) {
        TrampolineSpec t;
        t.n = n;
        t.spacing = 0.5;
        Scene s;
        s.trampolines = {t};
        const double per_link = 0.5 * t.stiffness * t.spacing * t.spacing;
        EXPECT_NEAR(energy(s, initial_state(s)).spring / per_link, 2.0 * n * (n - 1), 1e-9) << "n = " << n;
    }
}

TEST(Geometry, OnlyNeighbourLinksPullAtTheFlatStart) {
    // Zero rest length: each link pulls its ends together with k·spacing. A corner node has two
    // links, an edge node three, an interior node four that cancel.
    Scene s = test::seed_scene(false);
    s.gravity = 0;
    s.trampolines[0].theta_x = 0.4;
    s.trampolines[0].translation = Vec3(0, 3, -2);
    const ForceModel model(s);
    Forces f;
    model.evaluate(initial_state(s), f);
    const auto& t = s.trampolines[0];
    const double pull = t.stiffness * t.spacing;
    auto local_force = [&](int id) { return t.to_local(f.node.at(id) + t.translation); };
    EXPECT_TRUE(local_force(0).isApprox(Vec3(pull, pull, 0), 1e-12));
    EXPECT_TRUE(local_force(3).isApprox(Vec3(0, pull, 0), 1e-12));  // bottom edge, ix = 3
    EXPECT_TRUE(local_force(48).isApprox(Vec3(-pull, -pull, 0), 1e-12));
    EXPECT_LT(local_force(24).norm(), 1e-12);  // centre
    EXPECT_TRUE(local_force(6 + 7 * 3).isApprox(Vec3(-pull, 0, 0), 1e-12));  // right edge, iy = 3
}

TEST(Geometry, BoundaryNodesAreFixed) {
    const Scene s = test::seed_scene(false);
    const ForceModel model(s);
    int fixed = 0;
    for (int iy = 0; iy < 7; ++iy)
        for (int ix = 0; ix < 7; ++ix) {
            const bool boundary = ix == 0 || iy == 0 || ix == 6 || iy == 6;
            EXPECT_EQ(model.inverse_mass()[ix + 7 * iy] == 0.0, boundary) << ix << "," << iy;
            fixed += boundary;
        }
    EXPECT_EQ(fixed, 4 * (7 - 1));
}

}  // namespace
}  // namespace tramp
