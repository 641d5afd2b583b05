// Each scene the modal solution does not hold for is refused in one line naming its column or
// contact; a linear net without contact is not.
#include "modal/modal_refusal.hpp"

#include <gtest/gtest.h>

namespace tramp {
namespace {

Scene linear_net() {
    TrampolineSpec t;
    t.damping = 0;
    Scene s;
    s.trampolines = {t};
    return s;
}

void expect_refusal_naming(const std::string& why, const std::string& column) {
    EXPECT_EQ(why.rfind(column, 0), 0u) << why;
    EXPECT_EQ(why.find('\n'), std::string::npos) << why;
}

TEST(ModalRefusal, ALinearNetWithoutABallIsPredicted) {
    EXPECT_EQ(modal_refusal(linear_net(), 3.0, "rk4", true), "");
    EXPECT_EQ(modal_refusal(linear_net(), 3.0, "not_a_scheme", false), "") << "modal_exact has no step";
}

TEST(ModalRefusal, RestLengthDampingAndSizeAreNamedByTheirColumn) {
    Scene s = linear_net();
    s.trampolines[0].rest_length = 0.5;
    expect_refusal_naming(modal_scene_refusal(s, 3.0), "rest_length");
    s = linear_net();
    s.trampolines[0].damping = 10;
    expect_refusal_naming(modal_scene_refusal(s, 3.0), "damping");
    s = linear_net();
    s.trampolines[0].n = 33;  // 961 free nodes, above the dense eigensolver's 900
    expect_refusal_naming(modal_scene_refusal(s, 3.0), "n 33");
    s.trampolines[0].n = 32;
    EXPECT_EQ(modal_scene_refusal(s, 3.0), "");
}

TEST(ModalRefusal, ABallWithinReachIsRefusedAndOneThatNeverComesNearIsNot) {
    Scene s = linear_net();
    s.ball = BallSpec{};  // the seed ball, 7 m above the net: it lands within 3 s
    expect_refusal_naming(modal_scene_refusal(s, 3.0), "contact");
    s.ball->position.z() = 1000;  // falls 44 m in 3 s
    EXPECT_EQ(modal_scene_refusal(s, 3.0), "");
    expect_refusal_naming(modal_scene_refusal(s, 15.0), "contact");
}

TEST(ModalRefusal, AnIntegratorWithoutAStepMapIsRefusedForModalOnly) {
    expect_refusal_naming(modal_refusal(linear_net(), 3.0, "leapfrog", true), "integrator leapfrog");
}

}  // namespace
}  // namespace tramp
