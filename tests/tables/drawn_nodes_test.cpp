// Which nodes a picture draws (tables/drawn_nodes.hpp): at most K grid lines per axis with both
// edges, every line of a small net, and the nodes near the ball however fine the net.
#include "tables/drawn_nodes.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

namespace tramp {
namespace {

Scene flat_scene(int n, double spacing, double radius, int nets = 1) {
    Scene scene;
    for (int t = 0; t < nets; ++t) {
        TrampolineSpec net;
        net.n = n;
        net.spacing = spacing;
        net.translation = Vec3(0, 10.0 * t, 0);
        scene.trampolines.push_back(net);
    }
    BallSpec ball;
    ball.radius = radius;
    scene.ball = ball;
    return scene;
}

NodePosition flat_positions_of(const Scene& scene) {
    return [&scene](int i) {
        int t = 0;
        while (t + 1 < static_cast<int>(scene.trampolines.size()) && i >= scene.node_offset(t + 1)) ++t;
        const TrampolineSpec& net = scene.trampolines[static_cast<std::size_t>(t)];
        const int local = i - scene.node_offset(t);
        return net.flat_position(local % net.n, local / net.n);
    };
}

TEST(DrawnNodes, AtMostKLinesPerAxisWithBothEdges) {
    for (const int n : {3, 7, kDrawnLinesPerAxis, kDrawnLinesPerAxis + 1, 61, 145, 201, 1001}) {
        const std::vector<int> lines = drawn_lines(n);
        EXPECT_EQ(static_cast<int>(lines.size()), std::min(n, kDrawnLinesPerAxis)) << n;
        EXPECT_TRUE(std::is_sorted(lines.begin(), lines.end())) << n;
        EXPECT_EQ(std::set<int>(lines.begin(), lines.end()).size(), lines.size()) << "distinct, n = " << n;
        EXPECT_EQ(lines.front(), 0) << n;
        EXPECT_EQ(lines.back(), n - 1) << n;
        // Evenly spread: no gap more than one index wider than another.
        int widest = 0, narrowest = n;
        for (std::size_t i = 1; i < lines.size(); ++i) {
            widest = std::max(widest, lines[i] - lines[i - 1]);
            narrowest = std::min(narrowest, lines[i] - lines[i - 1]);
        }
        EXPECT_LE(widest - narrowest, 1) << n;
    }
}

TEST(DrawnNodes, ASmallNetKeepsEveryNode) {
    const Scene scene = flat_scene(7, 1, 2, 2);
    const std::vector<int> nodes = drawn_nodes(scene, flat_positions_of(scene), Vec3(0, 0, 7));
    ASSERT_EQ(static_cast<int>(nodes.size()), scene.total_nodes());
    for (int i = 0; i < scene.total_nodes(); ++i) EXPECT_EQ(nodes[static_cast<std::size_t>(i)], i);
}

TEST(DrawnNodes, AFineNetKeepsItsLatticeAndTheNodesNearTheBall) {
    const Scene scene = flat_scene(201, 0.03, 0.2);
    const NodePosition at = flat_positions_of(scene);
    // The ball touching the net's centre a little off the lattice.
    const Vec3 ball(0.05, -0.04, 0.19);
    const std::vector<int> near = nodes_near_ball(scene, at, ball);
    const std::vector<int> nodes = drawn_nodes(scene, at, ball);
    ASSERT_FALSE(near.empty());
    for (const int i : near) {
        EXPECT_LE((at(i) - ball).norm(), kNearBallRadii * 0.2 + 1e-12);
        EXPECT_TRUE(std::binary_search(nodes.begin(), nodes.end(), i)) << "near node " << i << " dropped";
    }
    // Every node within the reach is near (the limit is not reached here: about 190 nodes, a disc of 0.23 m radius at 3 cm spacing).
    int within = 0;
    for (int i = 0; i < scene.total_nodes(); ++i) within += (at(i) - ball).norm() <= kNearBallRadii * 0.2;
    EXPECT_EQ(static_cast<int>(near.size()), std::min(within, kNearBallNodeLimit));
    // The rest is the lattice: K × K nodes on kept lines in both directions.
    std::set<int> lattice;
    for (const int j : drawn_lines(201))
        for (const int i : drawn_lines(201)) lattice.insert(i + 201 * j);
    for (const int i : nodes) EXPECT_TRUE(lattice.count(i) || std::count(near.begin(), near.end(), i)) << i;
    EXPECT_LE(nodes.size(), static_cast<std::size_t>(kDrawnLinesPerAxis * kDrawnLinesPerAxis + kNearBallNodeLimit));
}

TEST(DrawnNodes, TheNearNodesAreTheNearestUpToTheLimit) {
    // A ball of radius 1 m over a 3 cm net: thousands of nodes within reach, the limit keeps the nearest.
    const Scene scene = flat_scene(201, 0.03, 1.0);
    const NodePosition at = flat_positions_of(scene);
    const Vec3 ball(0, 0, 0.5);
    const std::vector<int> near = nodes_near_ball(scene, at, ball);
    ASSERT_EQ(static_cast<int>(near.size()), kNearBallNodeLimit);
    double farthest_kept = 0;
    for (const int i : near) farthest_kept = std::max(farthest_kept, (at(i) - ball).norm());
    for (int i = 0; i < scene.total_nodes(); ++i) {
        if (std::find(near.begin(), near.end(), i) == near.end()) {
            EXPECT_GE((at(i) - ball).norm(), farthest_kept) << i;
        }
    }
}

TEST(DrawnNodes, TheGridDrawsEachKeptLineThroughItsDrawnNodesAndTheRestAsDots) {
    const Scene scene = flat_scene(201, 0.03, 0.2, 2);
    const NodePosition at = flat_positions_of(scene);
    const Vec3 ball(0.05, -0.04, 0.19);  // over net 0's centre
    const DrawnGrid grid = drawn_grid(scene, at, ball);
    ASSERT_EQ(grid.lines.size(), 2u * 2 * kDrawnLinesPerAxis) << "K rows and K columns of each net";
    const std::vector<int> drawn = drawn_nodes(scene, at, ball);
    std::multiset<int> seen(grid.dots.begin(), grid.dots.end());
    for (const auto& line : grid.lines) {
        EXPECT_TRUE(std::is_sorted(line.begin(), line.end())) << "each line in its order along the net";
        seen.insert(line.begin(), line.end());
    }
    // Every drawn node appears: a lattice node on its row and its column, a near node on the one
    // kept line through it or as a dot; nothing else is drawn.
    const std::vector<int> lines = drawn_lines(201);
    auto kept = [&](int index) { return std::binary_search(lines.begin(), lines.end(), index); };
    for (const int i : drawn) {
        const int local = i % (201 * 201);
        const std::size_t on = kept(local % 201) + kept(local / 201);
        EXPECT_EQ(seen.count(i), std::max<std::size_t>(on, 1)) << i;
    }
    EXPECT_EQ(std::set<int>(seen.begin(), seen.end()).size(), drawn.size());
}

TEST(DrawnNodes, NoBallNoNearNodes) {
    Scene scene = flat_scene(61, 0.1, 0.5);
    scene.ball.reset();
    EXPECT_TRUE(nodes_near_ball(scene, flat_positions_of(scene), Vec3::Zero()).empty());
    EXPECT_EQ(drawn_nodes(scene, flat_positions_of(scene), Vec3::Zero()).size(),
              static_cast<std::size_t>(kDrawnLinesPerAxis * kDrawnLinesPerAxis));
}

}  // namespace
}  // namespace tramp
