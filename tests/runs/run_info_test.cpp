// run_info.csv's `overrides`: what `tramp merge` compares, so equal effects must give equal text
// and different effects different text.
#include "runs/run_info.hpp"

#include <gtest/gtest.h>

namespace {

using tramp::overrides_text;
using tramp::parse_override;

std::vector<tramp::Override> parsed(const std::vector<std::string>& texts) {
    std::vector<tramp::Override> overrides;
    for (const auto& t : texts) overrides.push_back(parse_override(t));
    return overrides;
}

TEST(OverridesText, PlainSetsAreSortedWithTheLastValueOfEachKey) {
    EXPECT_EQ(overrides_text(parsed({"dt=1e-4", "ball_mass=2", "dt=2e-4"})), "ball_mass=2;dt=2e-4");
    EXPECT_EQ(overrides_text(parsed({"b=2", "a=1"})), overrides_text(parsed({"a=1", "b=2"})));
    EXPECT_EQ(overrides_text({}), "");
}

// A scale acts on what came before it, so the order is part of the effect: kept as typed.
TEST(OverridesText, ScalesAndEngineScopesKeepTheOrderTyped) {
    EXPECT_EQ(overrides_text(parsed({"stiffness=100", "model:stiffness*=1.01"})),
              "stiffness=100;model:stiffness*=1.01");
    EXPECT_NE(overrides_text(parsed({"stiffness*=2", "stiffness=100"})),
              overrides_text(parsed({"stiffness=100", "stiffness*=2"})));
}

}  // namespace
