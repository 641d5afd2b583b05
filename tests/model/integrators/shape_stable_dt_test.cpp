// shape_stable_dt (model/integrators/shape_stable_dt.hpp): the memo's step is never past the
// method's own bisected bound and at most the grid's 1% (plus the bisection's 1e-6) short of it,
// on boxes of every shape, and a second call on the same shape reads the same value.
#include "model/integrators/shape_stable_dt.hpp"

#include "model/integrators/dormand_prince5.hpp"
#include "model/integrators/rk4.hpp"

#include <gtest/gtest.h>

namespace tramp {
namespace {

ModeBounds box(double omega2_links, double omega2_contact, double damping) {
    ModeBounds b;
    b.omega2_links = omega2_links;
    b.omega2_contact = omega2_contact;
    b.damping = damping;
    return b;
}

TEST(ShapeStableDt, NeverPastTheBisectionAndWithinTheGrid) {
    const DormandPrince5 dp5;
    const Rk4 rk4;
    // Undamped, the seed's links and contact (Γ/Ω about 4), dashpot-dominated, and a box far
    // from the unit one (Ω = 1e4 rad/s): the scaling, not the memo's first shape, answers each.
    for (const ModeBounds& b : {box(4e4, 0, 0), box(4e4, 1e6, 800), box(4e4, 0, 800), box(1, 0, 50), box(1e8, 0, 3)}) {
        for (const Integrator* method : std::initializer_list<const Integrator*>{&dp5, &rk4}) {
            const double exact = method->stable_dt(b), memo = shape_stable_dt(*method, b);
            EXPECT_LE(memo, exact * (1 + 1e-6)) << method->name() << " Γ " << b.damping;
            // The grid is 1% apart; g falls at most as fast as 1/q (h·Γ ≤ a fixed bound), so one
            // grid step costs at most 1%, and each bisection leaves up to 1e-6.
            EXPECT_GE(memo, exact * (1 - 0.0101)) << method->name() << " Γ " << b.damping;
            EXPECT_EQ(shape_stable_dt(*method, b), memo);
        }
    }
}

TEST(ShapeStableDt, NoSpringAnswersDirectly) {
    const DormandPrince5 dp5;
    const ModeBounds dashpots = box(0, 0, 100);
    EXPECT_EQ(shape_stable_dt(dp5, dashpots), dp5.stable_dt(dashpots));
}

}  // namespace
}  // namespace tramp
