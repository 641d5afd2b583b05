// The modes of a linear net against what can be derived by hand: one free node, the grid
// Laplacian's known spectrum, and the static equilibrium as a zero of the link and weight forces.
#include "modal/net_modes.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace tramp {
namespace {

Scene linear_net(int n, double theta_x) {
    TrampolineSpec t;
    t.n = n;
    t.damping = 0;
    t.rest_length = 0;
    t.spacing = 0.4;
    t.node_mass = 0.05;
    t.stiffness = 800;
    t.theta_x = theta_x;
    t.translation = Vec3(0.3, -0.2, 1.5);
    Scene s;
    s.trampolines = {t};
    return s;
}

TEST(NetModes, OneFreeNodeHangsBelowItsFourLinksAtOmegaSqrtFourKOverM) {
    const Scene s = linear_net(3, 0.0);
    const TrampolineSpec& t = s.trampolines[0];
    const NetModes modes = net_modes(s, 0);
    ASSERT_EQ(modes.free_nodes, std::vector<int>{4});
    // Four links of k pull the node back: ω² = 4k/m; the weight m·g stretches them by m·g/(4k).
    EXPECT_NEAR(modes.omega2[0], 4 * t.stiffness / t.node_mass, 1e-9);
    const Vec3 centre = t.flat_position(1, 1);
    EXPECT_NEAR(modes.rest(0, 0), centre.x(), 1e-15);
    EXPECT_NEAR(modes.rest(0, 1), centre.y(), 1e-15);
    EXPECT_NEAR(modes.rest(0, 2), centre.z() - t.node_mass * s.gravity / (4 * t.stiffness), 1e-15);
}

TEST(NetModes, TheSpectrumIsTheGridLaplaciansAndTheShapesAreOrthonormal) {
    const int n = 7;
    const Scene s = linear_net(n, 0.0);
    const TrampolineSpec& t = s.trampolines[0];
    const NetModes modes = net_modes(s, 0);
    const double pi = 3.14159265358979323846, scale = t.stiffness / t.node_mass;
    // λ_pq = 4 − 2cos(pπ/(n−1)) − 2cos(qπ/(n−1)) for p, q in 1..n−2: the extremes.
    EXPECT_NEAR(modes.omega2[0], scale * (4 - 4 * std::cos(pi / (n - 1))), 1e-9 * scale);
    EXPECT_NEAR(modes.omega2[modes.omega2.size() - 1], scale * (4 + 4 * std::cos(pi / (n - 1))), 1e-9 * scale);
    const auto f = static_cast<Eigen::Index>(modes.free_nodes.size());
    EXPECT_LT((modes.shapes.transpose() * modes.shapes - Eigen::MatrixXd::Identity(f, f)).norm(), 1e-12);
}

TEST(NetModes, TheRestStateBalancesTheLinksAndTheWeightOnARotatedNet) {
    const int n = 6;
    const Scene s = linear_net(n, 0.4);
    const TrampolineSpec& t = s.trampolines[0];
    const NetModes modes = net_modes(s, 0);
    auto position = [&](int ix, int iy) -> Vec3 {
        if (t.is_boundary(ix, iy)) return t.flat_position(ix, iy);
        return modes.rest.row((iy - 1) * (n - 2) + (ix - 1)).transpose();
    };
    double worst = 0;
    for (int iy = 1; iy < n - 1; ++iy)
        for (int ix = 1; ix < n - 1; ++ix) {
            const Vec3 here = position(ix, iy);
            Vec3 force(0, 0, -t.node_mass * s.gravity);
            for (const auto& [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}})
                force += t.stiffness * (position(ix + dx, iy + dy) - here);
            worst = std::max(worst, force.norm());
        }
    // Positions of O(1) m times k = 800 N/m: round-off of 1e-16 m per position is 1e-13 N.
    EXPECT_LT(worst, 1e-11);
}

}  // namespace
}  // namespace tramp
