// The net's footprint and its cells as a ball sees them (core/scene.hpp): a local point outside
// the plate's square grown by a margin, and a ball that fits between a cell's corner nodes.
#include "core/scene.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace tramp {
namespace {

TEST(Footprint, OutsideTheSquareGrownByTheMargin) {
    const TrampolineSpec t;  // 7 × 7 nodes 1 m apart: half width 3 m
    EXPECT_FALSE(t.outside_footprint(Vec3(3, -3, 5)));
    EXPECT_TRUE(t.outside_footprint(Vec3(3.01, 0, 0)));
    EXPECT_TRUE(t.outside_footprint(Vec3(0, -3.01, 0)));
    EXPECT_FALSE(t.outside_footprint(Vec3(4.9, 0, 0), 2)) << "within the margin";
    EXPECT_TRUE(t.outside_footprint(Vec3(0, 5.1, 0), 2));
    EXPECT_FALSE(t.outside_footprint(Vec3(std::numeric_limits<double>::quiet_NaN(), 0, 0)))
        << "a point that is not a number is outside nothing";
}

// In the net's own frame: a net tilted by a right angle stands in the x–z plane, so a point
// straight above its centre lies along its v.
TEST(Footprint, InTheNetsOwnFrame) {
    TrampolineSpec t;
    t.theta_x = M_PI / 2;
    t.translation = Vec3(10, 0, 0);
    EXPECT_TRUE(t.outside_footprint(t.to_local(Vec3(10, 0, 3.5))));
    EXPECT_FALSE(t.outside_footprint(t.to_local(Vec3(10, 5, 2.5))));
    EXPECT_TRUE(t.outside_footprint(t.to_local(Vec3(0, 0, 0))));
}

// A cell's corner nodes lie spacing/√2 from its centre: 0.7071 m on the seed net.
TEST(Footprint, ABallFitsThroughACellUpToSpacingOverRootTwo) {
    TrampolineSpec t;
    EXPECT_TRUE(t.fits_through_a_cell(0.70));
    EXPECT_FALSE(t.fits_through_a_cell(0.71));
    t.spacing = 2;
    EXPECT_TRUE(t.fits_through_a_cell(1.41));
    EXPECT_FALSE(t.fits_through_a_cell(1.42));
}

}  // namespace
}  // namespace tramp
