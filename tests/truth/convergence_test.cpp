// Richardson extrapolation with the grid convergence index (truth/convergence.hpp), on sequences
// whose limit and order are known by construction.
#include "truth/convergence.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace tramp {
namespace {

TEST(Richardson, SecondOrderSequenceGivesItsLimitOrderAndGci) {
    // f(h) = 5 + 0.3·h² at h = 4, 2, 1: f = 9.8, 6.2, 5.3.
    const Extrapolation e = richardson(5 + 0.3 * 16, 5 + 0.3 * 4, 5 + 0.3 * 1);
    ASSERT_TRUE(e.observed_order.has_value());
    EXPECT_NEAR(*e.observed_order, 2.0, 1e-12);
    EXPECT_NEAR(e.value, 5.0, 1e-12);
    // GCI = 1.25·|f₁ − f₂|/(2ᵖ − 1) = 1.25·0.9/3.
    EXPECT_NEAR(e.error_estimate, 0.375, 1e-12);
    EXPECT_GE(e.error_estimate, std::abs(5.3 - e.value));  // it does bound the finest value's error
}

TEST(Richardson, FirstOrderSequenceFromAbove) {
    // f(h) = 1 − 0.1·h at h = 4, 2, 1: converging from below to 1.
    const Extrapolation e = richardson(0.6, 0.8, 0.9);
    ASSERT_TRUE(e.observed_order.has_value());
    EXPECT_NEAR(*e.observed_order, 1.0, 1e-12);
    EXPECT_NEAR(e.value, 1.0, 1e-12);
}

TEST(Richardson, NonMonotoneSequenceHasNoOrderAndKeepsTheFullLastChange) {
    const Extrapolation e = richardson(1.0, 2.0, 1.5);
    EXPECT_FALSE(e.observed_order.has_value());
    EXPECT_DOUBLE_EQ(e.value, 1.5);
    EXPECT_DOUBLE_EQ(e.error_estimate, 0.5);
}

TEST(Richardson, ConvergedSequenceHasNoError) {
    // Already exact at every dt (free fall under velocity Verlet, say).
    const Extrapolation e = richardson(2.5, 2.5, 2.5);
    EXPECT_DOUBLE_EQ(e.value, 2.5);
    EXPECT_DOUBLE_EQ(e.error_estimate, 0.0);
}

}  // namespace
}  // namespace tramp
