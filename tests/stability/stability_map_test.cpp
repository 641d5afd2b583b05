#include "studies/stability_map.hpp"

#include "model/integrators/integrator.hpp"
#include "tables/case_table.hpp"

#include <gtest/gtest.h>

namespace tramp {
namespace {

const std::filesystem::path kCases = std::filesystem::path(TRAMP_SOURCE_DIR) / "cases";

TEST(StabilityMap, TheEstimateIsSafeAndTheBisectionFindsTheEdge) {
    CaseSpec family = load_cases(kCases, {}, {"seed_drop"}).cases.front();
    family.scene.ball->position.z() = family.scene.ball->radius + 0.2;
    family.run.duration = 0.6;
    const auto map = stability_map(family, {"symplectic_euler"}, {1e5, 1e6});
    ASSERT_EQ(map.size(), 2u);
    for (const auto& p : map) {
        // Safe: the measured limit is at least the estimate. (Far from tight with contact: a
        // contact lasts a few dozen steps, too few for an unstable mode to grow, and the bound
        // pairs the net's most damped mode with the ball held by every node under it.)
        EXPECT_GE(p.dt_largest_stable, p.dt_estimate) << p.contact_stiffness;
        EXPECT_FALSE(p.capped) << p.contact_stiffness;
        EXPECT_TRUE(runs_stably(family, 0.99 * p.dt_largest_stable)) << p.contact_stiffness;
        // The bisection's 1%: a little above the edge it fails.
        CaseSpec c = family;
        c.scene.ball->contact_stiffness = p.contact_stiffness;
        EXPECT_FALSE(runs_stably(c, 1.02 * p.dt_largest_stable)) << p.contact_stiffness;
    }
    // A stiffer penalty can only shrink the stable dt.
    EXPECT_LE(map[1].dt_largest_stable, map[0].dt_largest_stable * 1.01);
}

TEST(StabilityMap, TheBareNetsDashpotsSetItsEdgeWhereTheDampedConditionSays) {
    // seed_rest on symplectic Euler: no contact, so the damped condition on the net's own modes
    // is nearly the whole story. The estimate (2.52e-3 s) pairs the stiffest mode with the most
    // damped one; the flat net's worst in-plane mode has ω² = 37 300 and 2γ = 373 1/s, unstable
    // from 4.4e-3 s (ratio 1.74), but a net falling straight down excites it only through
    // round-off, so over 60 s the run survives to 5.2e-3 s: measured ratio 2.05.
    const CaseSpec c = load_cases(kCases, {}, {"seed_rest"}).cases.front();
    const StabilityRow p = measure_stability(c, "symplectic_euler", 60);
    EXPECT_GE(p.ratio(), 1.74);
    EXPECT_LT(p.ratio(), 2.5);
    EXPECT_EQ(p.duration, 60);
}

TEST(StabilityMap, EveryPointOfTheMapIsWrittenWithItsRatio) {
    const CaseLibrary library = load_cases(kCases, {}, {"seed_rest"});
    const std::vector<const CaseSpec*> cases = {&library.cases.front()};
    const auto map = case_stability_map(cases, {"symplectic_euler", "rk4"}, 2);
    ASSERT_EQ(map.size(), 2u);
    EXPECT_EQ(map[0].integrator, "symplectic_euler");
    EXPECT_EQ(map[1].integrator, "rk4");
    for (const auto& p : map) EXPECT_GE(p.ratio(), 1.0) << p.integrator;
}

}  // namespace
}  // namespace tramp
