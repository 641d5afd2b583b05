// replay.csv's rows as a run records them (runs/replay_frames.hpp): the moments 0, 1/50, …, 1 of
// the run, at each the drawn nodes (tables/drawn_nodes.hpp) and the ball, within the stated
// budget; a run without a ball, or one that writes nothing, records none.
#include "runs/replay_frames.hpp"

#include "runs/output_budget.hpp"
#include "runs/runner.hpp"
#include "tables/drawn_nodes.hpp"
#include "tests/support/test_folder.hpp"
#include "tests/support/test_scenes.hpp"

#include <gtest/gtest.h>

#include <set>

namespace tramp {
namespace {

TEST(ReplayFrames, TheMomentsAreTheStartAndTheEndOfEachPart) {
    auto moments = [](long steps, long parts) {
        std::vector<long> at;
        for (long k = 0; k <= steps; ++k)
            if (is_picture_moment(k, steps, parts)) at.push_back(k);
        return at;
    };
    const std::vector<long> long_run = moments(1000, kReplayFrames);
    ASSERT_EQ(long_run.size(), static_cast<std::size_t>(kReplayFrames + 1));
    EXPECT_EQ(long_run.front(), 0);
    EXPECT_EQ(long_run.back(), 1000);
    for (std::size_t i = 1; i < long_run.size(); ++i) EXPECT_EQ(long_run[i] - long_run[i - 1], 1000 / kReplayFrames);
    EXPECT_EQ(moments(10, kReplayFrames).size(), 11u) << "a run shorter than its parts: every step";
    EXPECT_EQ(moments(7, 4), (std::vector<long>{0, 2, 4, 6, 7})) << "the snapshots' rule, quarters";
}

CaseSpec drop_on(int n, double spacing, double radius) {
    CaseSpec c;
    c.name = "drop";
    c.scene.trampolines.push_back(TrampolineSpec{});
    c.scene.trampolines[0].n = n;
    c.scene.trampolines[0].spacing = spacing;
    BallSpec ball;
    ball.radius = radius;
    ball.position = Vec3(0, 0, radius + 0.05);
    c.scene.ball = ball;
    c.run.dt = 2e-4;
    c.run.duration = 0.04;
    c.engines = {"model"};
    return c;
}

TEST(ReplayFrames, ARunWithABallRecordsItsDrawnNodesAtEachMomentWithinTheBudget) {
    const test::TempFolder folder;
    const CaseSpec c = drop_on(61, 0.1, 0.5);
    const EngineResult r = run_engine(c, "model", {0, folder.path()}, {false, false, true});
    ASSERT_TRUE(r.failures.empty()) << r.failures.front().message;
    std::set<double> times;
    for (const ReplayRow& row : r.replay) times.insert(row.time);
    EXPECT_EQ(times.size(), static_cast<std::size_t>(kReplayFrames + 1));
    EXPECT_DOUBLE_EQ(*times.rbegin(), c.run.duration);
    EXPECT_LE(static_cast<long>(r.replay.size()), replay_row_budget(c.scene));
    // The first moment is the flat net under the ball: its lattice and its near nodes, each once.
    const NodeArrays flat = flat_positions(c.scene);
    const std::vector<int> expected = drawn_nodes(
        c.scene, [&](int i) { return flat.at(i); }, c.scene.ball->position);
    std::vector<int> first;
    for (const ReplayRow& row : r.replay)
        if (row.time == 0) first.push_back(row.node);
    EXPECT_EQ(first, expected);
    EXPECT_GT(expected.size(), static_cast<std::size_t>(kDrawnLinesPerAxis * kDrawnLinesPerAxis))
        << "nodes near the ball beside the lattice";
}

TEST(ReplayFrames, TheOutputBudgetCountsTheReplayOfARunWithABall) {
    CaseSpec c = drop_on(201, 0.03, 0.2);
    const std::uintmax_t with_ball = estimated_output_bytes({{&c, "model"}}, 0).snapshots;
    // 40 401 nodes: no snapshots, so the part is the replay's budget alone: 51 × (21² + 256) rows.
    EXPECT_EQ(with_ball, static_cast<std::uintmax_t>(replay_row_budget(c.scene)) * kSnapshotRowBytes);
    EXPECT_EQ(replay_row_budget(c.scene),
              (kReplayFrames + 1) * (kDrawnLinesPerAxis * kDrawnLinesPerAxis + kNearBallNodeLimit));
    c.scene.ball.reset();
    EXPECT_EQ(estimated_output_bytes({{&c, "model"}}, 0).snapshots, 0u);
}

TEST(ReplayFrames, NoBallOrNoOutputFolderRecordsNone) {
    const test::TempFolder folder;
    CaseSpec c = drop_on(7, 1, 2);
    EXPECT_TRUE(run_engine(c, "model", {}, {false, false, true}).replay.empty()) << "nothing is written";
    c.scene.ball.reset();
    EXPECT_TRUE(run_engine(c, "model", {0, folder.path()}, {false, false, true}).replay.empty()) << "no ball";
}

}  // namespace
}  // namespace tramp
