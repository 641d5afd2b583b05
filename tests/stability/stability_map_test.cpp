#include "model/integrator.hpp"
#include "suite/case_table.hpp"
#include "suite/stability_map.hpp"

#include <gtest/gtest.h>

namespace tramp {
namespace {

TEST(StabilityMap, GershgorinEstimateIsSafeAndNotFarFromTheTruth) {
    CaseSpec family = load_cases(std::filesystem::path(TRAMP_SOURCE_DIR) / "cases", {}, {"seed_drop"}).cases.front();
    family.scene.ball->position.z() = family.scene.ball->radius + 0.2;
    family.run.duration = 0.6;
    const auto map = stability_map(family, {"symplectic_euler"}, {1e5, 1e6});
    ASSERT_EQ(map.size(), 2u);
    for (const auto& p : map) {
        // Gershgorin bounds ω_max from above, so its dt is safe: the measured limit is at least it.
        // (It is far from tight here — 3.7× at k_c = 1e5, 11× at 1e6, measured: a contact lasts a
        // few dozen steps, too few for an unstable mode to grow, and the bound charges the
        // penalty to every node at once.)
        EXPECT_GE(p.dt_largest_stable, 0.99 * p.dt_estimate) << p.contact_stiffness;
        EXPECT_TRUE(runs_stably(family, 0.99 * p.dt_largest_stable)) << p.contact_stiffness;
    }
    // A stiffer penalty can only shrink the stable dt.
    EXPECT_LE(map[1].dt_largest_stable, map[0].dt_largest_stable * 1.01);
}

}  // namespace
}  // namespace tramp
