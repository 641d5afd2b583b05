// runs/order_of_accuracy.hpp on the vibrating_ cases: every level the model runs is far above its
// round-off, the slope is the scheme's order, and a scene without the modes is refused.
#include "runs/order_of_accuracy.hpp"

#include "tests/support/check_rows.hpp"

#include <gtest/gtest.h>

#include <iostream>

namespace tramp {
namespace {

TEST(OrderOfAccuracy, TheModelsRk4ShowsOrderFourOnEveryLevel) {
    const CaseSpec& c = test::case_library().find("vibrating_rk4");
    const ObservedOrder o = observed_order(c, "model");
    ASSERT_TRUE(o.order) << o.why;
    ASSERT_EQ(o.levels.size(), static_cast<std::size_t>(kOrderLevels));
    for (const OrderLevel& l : o.levels) {
        std::cout << "dt " << l.dt << " s: error " << l.error << " m, round-off " << l.round_off << " m\n";
        EXPECT_TRUE(l.counts) << l.dt;
    }
    // The least-squares slope over four levels of rk4's h⁴ error (docs/integrators.md: order 4).
    EXPECT_NEAR(*o.order, 4.0, 0.2);
    EXPECT_GT(o.levels[0].error, o.levels[3].error * 1000) << "8⁴ = 4096 between dt and dt/8";
}

TEST(OrderOfAccuracy, ModalAgainstItselfHasNoRoundOffAndTheSameOrder) {
    const CaseSpec& c = test::case_library().find("vibrating_velocity_verlet");
    const ObservedOrder o = observed_order(c, "modal");
    ASSERT_TRUE(o.order) << o.why;
    for (const OrderLevel& l : o.levels) EXPECT_EQ(l.round_off, 0.0) << l.dt;
    EXPECT_NEAR(*o.order, 2.0, 0.1);
}

TEST(OrderOfAccuracy, ASceneTheModesDoNotHoldIsRefused) {
    CaseSpec c = test::case_library().find("vibrating_rk4");
    c.scene.trampolines[0].damping = 1;
    EXPECT_THROW(observed_order(c, "model"), std::invalid_argument);
}

}  // namespace
}  // namespace tramp
