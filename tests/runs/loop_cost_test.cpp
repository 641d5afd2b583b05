// runs/loop_cost.hpp: the loop's CPU time split between integration, observation and recording
// in the proportion of the work each part does, and a paused part counted in none.
#include "runs/loop_cost.hpp"

#include "runs/cpu_time.hpp"

#include <gtest/gtest.h>

namespace tramp {
namespace {

// Work of a fixed size: `units` rounds of a dependent multiply-add the compiler cannot drop.
double burn(int units) {
    volatile double x = 1.0;
    for (int i = 0; i < units * 100; ++i) x = x * 1.0000001 + 1e-9;
    return x;
}

constexpr int kSteps = 3000;
constexpr int kStepUnits = 10;  // ~1 µs of work, a few seed steps

TEST(LoopCost, SplitsTheLoopInTheProportionOfEachPartsWork) {
    LoopCost cost;
    cost.start();
    const double cpu_start = thread_cpu_seconds();
    for (long k = 1; k <= kSteps; ++k) {
        cost.begin_step(k);
        burn(kStepUnits);
        cost.end_part(LoopPart::integration);
        burn(3 * kStepUnits);
        cost.end_part(LoopPart::observation);
    }
    cost.stop();
    const double cpu = thread_cpu_seconds() - cpu_start;
    const double integration = cost.seconds(LoopPart::integration);
    const double observation = cost.seconds(LoopPart::observation);
    EXPECT_GT(cost.samples(), kSteps / LoopCost::kSampleStride / 2);  // few samples dropped as interrupted
    EXPECT_EQ(cost.seconds(LoopPart::recording), 0.0);
    // The split shares out the loop's own CPU time (the second clock read adds a little).
    EXPECT_NEAR(integration + observation, cpu, 0.05 * cpu);
    // 3× the work: the shared machine's frequency and cache noise moves single samples by tens of
    // percent, the ratio of ~180 of them by much less; ±30% still tells 3 from 2 or 4.
    EXPECT_NEAR(observation / integration, 3.0, 0.9);
}

TEST(LoopCost, APausedWriteCountsInNoPart) {
    LoopCost cost;
    cost.start();
    for (long k = 1; k <= kSteps; ++k) {
        cost.begin_step(k);
        burn(kStepUnits);
        cost.end_part(LoopPart::integration);
        if (k % 100 == 0) {  // a frame: 100× a step's work, every 100 steps
            cost.pause();
            burn(100 * kStepUnits);
            cost.resume();
        }
        burn(kStepUnits);
        cost.end_part(LoopPart::observation);
    }
    cost.stop();
    const double integration = cost.seconds(LoopPart::integration);
    const double observation = cost.seconds(LoopPart::observation);
    // Counted, the frames would double the total and land in a part; paused, the parts stay equal.
    EXPECT_NEAR(observation / integration, 1.0, 0.3);
}

TEST(LoopCost, AShortRunIsStillSplit) {
    LoopCost cost;
    cost.start();
    cost.begin_step(1);
    burn(kStepUnits);
    cost.end_part(LoopPart::integration);
    cost.end_part(LoopPart::observation);
    cost.stop();
    EXPECT_EQ(cost.samples(), 1);
    EXPECT_GT(cost.seconds(LoopPart::integration), 0.0);
}

}  // namespace
}  // namespace tramp
