#include "core/state.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace tramp {
namespace {

TEST(NodeArrays, AllFiniteFindsAnyNanOrInfinityInEveryAxisAndPosition) {
    // 11 nodes: positions 0–7 fall in the four-wide loop, 8–10 in its tail.
    const double bad_values[] = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                                 -std::numeric_limits<double>::infinity()};
    NodeArrays arrays;
    arrays.resize(11);
    arrays.set_zero();
    arrays.x[3] = 1e308;  // huge but finite
    arrays.y[9] = -1e-320;  // subnormal
    EXPECT_TRUE(arrays.all_finite());
    for (int axis = 0; axis < 3; ++axis)
        for (int i = 0; i < arrays.size(); ++i)
            for (double bad : bad_values) {
                NodeArrays broken = arrays;
                Eigen::ArrayXd& component = axis == 0 ? broken.x : axis == 1 ? broken.y : broken.z;
                component[i] = bad;
                EXPECT_FALSE(broken.all_finite()) << "axis " << axis << ", node " << i << ", value " << bad;
            }
}

}  // namespace
}  // namespace tramp
