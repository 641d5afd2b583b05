// The random scenes of `tramp validate --random` (validation/random_scenes.hpp): the same seed draws the
// same tables, every drawn case loads and is physical and stable by the stated rules.
#include "validation/random_scenes.hpp"

#include "model/integrators/integrator.hpp"
#include "runs/runner.hpp"
#include "tables/case_table.hpp"
#include "tests/support/test_folder.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace tramp {
namespace {

TEST(RandomScenes, ASeedDrawsTheSameTablesEveryTime) {
    const RandomTables a = draw_random_tables(6, 7), b = draw_random_tables(6, 7), c = draw_random_tables(6, 8);
    EXPECT_EQ(a.scenes, b.scenes);
    EXPECT_EQ(a.cases, b.cases);
    EXPECT_NE(a.cases, c.cases);
    EXPECT_NE(a.cases.find("random_s7_6,"), std::string::npos) << "case names carry the seed";
}

TEST(RandomScenes, EveryDrawnCaseIsPhysicalAndStable) {
    test::TempFolder dir;
    const RandomTables t = draw_random_tables(40, 1);
    test::write_text(dir.path() / "scenes.csv", t.scenes);
    test::write_text(dir.path() / "cases.csv", t.cases);
    const CaseLibrary library = load_cases(dir.path());  // every cell in its domain, every scene valid
    ASSERT_EQ(library.cases.size(), 40u);
    int with[4] = {0, 0, 0, 0};
    for (const auto& c : library.cases) {
        ASSERT_TRUE(c.scene.ball);
        const BallSpec& b = *c.scene.ball;
        ++with[c.scene.trampolines.size()];
        EXPECT_NO_THROW(preflight(c, "model")) << c.name << ": dt above the estimate";
        EXPECT_LE(c.run.dt, 0.5 * make_integrator("symplectic_euler")->dt_limit(c.scene) * (1 + 1e-12)) << c.name;
        double previous_far_edge = -INFINITY;
        for (const auto& net : c.scene.trampolines) {
            EXPECT_GT(b.radius * b.radius, net.spacing * net.spacing / 2)
                << c.name << ": the ball slips through a cell";
            EXPECT_LE(b.mass * c.scene.gravity, 0.2 * net.stiffness * net.spacing) << c.name << ": too heavy";
            EXPECT_GE(net.rest_length, 0);
            EXPECT_LT(net.rest_length, net.spacing) << c.name << ": the net is not in tension";
            // Side by side along +y, never touching.
            EXPECT_GT(net.translation.y() - net.half_width(), previous_far_edge) << c.name;
            previous_far_edge = net.translation.y() + net.half_width();
        }
        // The ball starts clear of net 0.
        const TrampolineSpec& first = c.scene.trampolines.front();
        EXPECT_GT(b.position.z() - b.radius, first.half_width() * std::abs(std::sin(first.theta_x))) << c.name;
    }
    EXPECT_GT(with[1], 0);
    EXPECT_GT(with[2], 0);
    EXPECT_GT(with[3], 0);
}

}  // namespace
}  // namespace tramp
