// validate_scene (core/scene.hpp) names the parameter it refuses as the tables name it, so the
// loader points at the cell without reading the message.
#include "core/scene.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace tramp {
namespace {

Scene seed() {
    Scene s;
    s.trampolines = {TrampolineSpec{}, TrampolineSpec{}};
    s.ball = BallSpec{};
    return s;
}

InvalidParameter refusal(const Scene& s) {
    try {
        validate_scene(s);
    } catch (const InvalidParameter& e) {
        return e;
    }
    ADD_FAILURE() << "accepted";
    return InvalidParameter("", "");
}

TEST(ValidateScene, NamesTheParameterTheRuleAndTheTrampoline) {
    Scene s = seed();
    s.trampolines[1].spacing = 0;
    const InvalidParameter e = refusal(s);
    EXPECT_EQ(e.parameter(), "spacing");
    EXPECT_EQ(e.rule(), "spacing must be > 0");
    EXPECT_EQ(e.trampoline(), 1);
    EXPECT_STREQ(e.what(), "spacing must be > 0 (trampoline 1)");
}

TEST(ValidateScene, NamesTheFirstNonFiniteComponent) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    Scene s = seed();
    s.trampolines[0].translation.y() = nan;
    EXPECT_EQ(refusal(s).parameter(), "y");
    s = seed();
    s.ball->velocity.z() = nan;
    const InvalidParameter e = refusal(s);
    EXPECT_EQ(e.parameter(), "ball_vz");
    EXPECT_EQ(e.trampoline(), -1);
}

TEST(ValidateScene, AcceptsTheDefaults) { EXPECT_NO_THROW(validate_scene(seed())); }

}  // namespace
}  // namespace tramp
