// Drawing decimated (docs/cli.md, "Drawing the nets and curves"): a curve keeps at most two points
// per pixel column with each column's extremes; a net picture draws at most K grid lines per axis
// and every node near the ball; the replay keeps its frames within the page's budget, and a case
// without a ball has none.
#include "core/state.hpp"
#include "reports/charts.hpp"
#include "reports/plot.hpp"
#include "reports/replay.hpp"
#include "tables/drawn_nodes.hpp"
#include "xml_check.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace tramp::reports {
namespace {

std::size_t count_of(const std::string& doc, const std::string& what) {
    std::size_t n = 0;
    for (auto at = doc.find(what); at != std::string::npos; at = doc.find(what, at + 1)) ++n;
    return n;
}

TEST(Decimation, ACurveKeepsAtMostTwoPointsPerPixelColumnWithItsExtremes) {
    // 20 000 samples of a fast oscillation over 400 px: 50 a column, each column with a peak and a trough.
    std::vector<Point> points;
    for (int i = 0; i < 20000; ++i) points.push_back({i * 0.02, 100 + 80 * std::sin(i * 0.37)});
    const std::vector<Point> kept = thin_points(points);
    std::map<double, std::vector<Point>> by_column, kept_by_column;
    for (const Point& p : points) by_column[std::floor(p.x)].push_back(p);
    for (const Point& p : kept) kept_by_column[std::floor(p.x)].push_back(p);
    ASSERT_EQ(kept_by_column.size(), by_column.size()) << "every column keeps a point";
    for (const auto& [column, all] : by_column) {
        const auto& k = kept_by_column[column];
        EXPECT_LE(k.size(), 2u) << "column " << column;
        auto by_y = [](const Point& a, const Point& b) { return a.y < b.y; };
        const double lo = std::min_element(all.begin(), all.end(), by_y)->y;
        const double hi = std::max_element(all.begin(), all.end(), by_y)->y;
        EXPECT_EQ(std::min_element(k.begin(), k.end(), by_y)->y, lo) << "column " << column;
        EXPECT_EQ(std::max_element(k.begin(), k.end(), by_y)->y, hi) << "column " << column;
    }
    EXPECT_TRUE(std::is_sorted(kept.begin(), kept.end(), [](const Point& a, const Point& b) { return a.x < b.x; }))
        << "the kept points stay in their order";
}

// A case on one n × n flat net at spacing s with a ball of radius r resting at its centre.
CaseData fine_case(int n, double spacing, double radius) {
    CaseData c;
    c.name = "fine";
    CaseSpec spec;
    spec.name = "fine";
    TrampolineSpec net;
    net.n = n;
    net.spacing = spacing;
    spec.scene.trampolines = {net};
    BallSpec ball;
    ball.radius = radius;
    ball.position = Vec3(0.01, 0.02, radius * 0.9);
    spec.scene.ball = ball;
    c.spec = spec;
    return c;
}

TEST(Decimation, TheFlatSceneOfAFineNetDrawsAtMostKLinesPerAxisAndTheNodesNearTheBall) {
    const CaseData c = fine_case(201, 0.03, 0.2);
    const std::string doc = scene_chart(c);
    EXPECT_FALSE(test::xml_error(doc));
    // The nets' one path: a piece (an M) per kept line, K rows and K columns.
    const auto net = doc.find("<path d=\"");
    ASSERT_NE(net, std::string::npos);
    EXPECT_EQ(count_of(doc.substr(net, doc.find('"', net + 9) - net), "M"), 2u * kDrawnLinesPerAxis);
    // The near nodes on no kept line as dots (tables/drawn_nodes.hpp's drawn_grid).
    const Scene& scene = c.spec->scene;
    const NodeArrays flat = flat_positions(scene);
    const DrawnGrid grid = drawn_grid(
        scene, [&](int i) { return flat.at(i); }, scene.ball->position);
    ASSERT_FALSE(grid.dots.empty()) << "the ball is meant to dent a patch between the kept lines";
    EXPECT_EQ(count_of(doc, "r=\"0.9\""), grid.dots.size());
    EXPECT_LT(doc.size(), 30'000u) << "a 201 × 201 net drawn in kilobytes, not a megabyte";
}

// Frames of a ball falling onto a 61 × 61 net, the replay rows as runs/ writes them.
std::vector<ReplayFrame> falling_ball(const Scene& scene, int frames) {
    const NodeArrays flat = flat_positions(scene);
    std::vector<ReplayFrame> out;
    for (int k = 0; k < frames; ++k) {
        ReplayFrame f;
        f.time = 0.01 * k;
        f.ball = Vec3(0, 0, 2 - 0.015 * k);
        for (const int i : drawn_nodes(
                 scene, [&](int j) { return flat.at(j); }, f.ball)) {
            f.nodes.push_back(i);
            const double dent = (f.ball - flat.at(i)).norm() < 1 ? 5e-4 * k : 0;  // m
            f.positions.push_back(flat.at(i) - Vec3(0, 0, dent));
        }
        out.push_back(std::move(f));
    }
    return out;
}

TEST(Decimation, AReplayKeepsItsFramesWithinThePageBudgetAndACaseWithoutABallHasNone) {
    CaseData c = fine_case(61, 0.1, 0.5);
    EngineRun run;
    run.engine = "model";
    run.replay = falling_ball(c.spec->scene, kReplayFrames + 1);
    c.runs = {run};
    const std::string figure = replay_figure(c);
    ASSERT_FALSE(figure.empty());
    EXPECT_FALSE(test::xml_error(figure));
    const auto data_at = figure.find("\"t\":[");
    ASSERT_NE(data_at, std::string::npos);
    const std::size_t frames = count_of(figure.substr(data_at, figure.find(']', data_at) - data_at), ",") + 1;
    EXPECT_LE(frames, static_cast<std::size_t>(kReplayPageFrames));
    EXPECT_GE(frames, 2u);
    // The budget bounds the nodes' characters; the ball, times and markup come on top.
    EXPECT_LT(figure.size(), kReplayPageBytes + 3000);
    EXPECT_NE(figure.find("max=\"" + std::to_string(frames - 1) + "\""), std::string::npos)
        << "slider spans the frames";

    c.spec->scene.ball.reset();
    EXPECT_EQ(replay_figure(c), "") << "no ball, no replay";
    c = fine_case(61, 0.1, 0.5);
    EXPECT_EQ(replay_figure(c), "") << "no replay.csv, no replay";
}

}  // namespace
}  // namespace tramp::reports
