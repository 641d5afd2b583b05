// dormand_prince5 (model/integrators/dormand_prince5.hpp), contact_events' step: its stability polynomial and
// region against values derived here independently of its tableau code, and its step on the seed
// net being the one contact_events takes in flight. Its order is measured by the Order test on
// contact_events, which without a ball is this method at dt (integrator_order_test.cpp).
#include "model/integrators/dormand_prince5.hpp"

#include "tests/support/test_scenes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>

namespace tramp {
namespace {

// Dormand–Prince's R(z) as published (Hairer, Nørsett & Wanner, Solving ODEs I, II.4):
// e^z's Taylor polynomial to z⁵ and z⁶/600.
std::complex<double> published_factor(std::complex<double> z) {
    std::complex<double> r = 1, term = 1;
    for (int k = 1; k <= 5; ++k) term *= z / static_cast<double>(k), r += term;
    return r + std::pow(z, 6) / 600.0;
}

// The first y (or x) at which |R| exceeds 1 walking out along the imaginary (or negative real)
// axis, bisected from a fine scan.
double first_exit(std::complex<double> direction) {
    double inside = 0, outside = 0;
    for (double y = 1e-3;; y += 1e-3)
        if (std::abs(published_factor(y * direction)) > 1 + 1e-12) {
            outside = y;
            break;
        } else {
            inside = y;
        }
    for (int k = 0; k < 60; ++k) {
        const double middle = 0.5 * (inside + outside);
        (std::abs(published_factor(middle * direction)) > 1 + 1e-12 ? outside : inside) = middle;
    }
    return inside;
}

TEST(DormandPrince5, StabilityPolynomialIsThePublishedOne) {
    const Eigen::VectorXd c = DormandPrince5::stability_coefficients();
    ASSERT_EQ(c.size(), 7);
    double factorial = 1;
    for (int k = 0; k <= 5; ++k) {
        if (k > 0) factorial *= k;
        // Fifth order: R agrees with e^z to z⁵. 1e-14: the tableau's fractions rounded to doubles
        // and summed over six stages.
        EXPECT_NEAR(c[k], 1 / factorial, 1e-14) << "z^" << k;
    }
    EXPECT_NEAR(c[6], 1.0 / 600, 1e-14);
}

TEST(DormandPrince5, StableDtIsTheRegionsExtentAlongEachAxis) {
    // Undamped modes up to Ω: the imaginary-axis extent over Ω (0.997); dashpots alone up to Γ: the
    // real-axis extent over Γ (3.31). 2e-3: the stated limit samples the boundary at 2000 points and
    // bisects to 1e-6.
    ModeBounds undamped;
    undamped.omega2_links = 200.0 * 200.0;
    EXPECT_NEAR(DormandPrince5().stable_dt(undamped) * 200, first_exit({0, 1}), 2e-3);
    ModeBounds dashpots;
    dashpots.damping = 746;
    EXPECT_NEAR(DormandPrince5().stable_dt(dashpots) * 746, first_exit({-1, 0}), 2e-3);
    EXPECT_NEAR(first_exit({0, 1}), 0.997, 1e-3);  // the figures the header states
    EXPECT_NEAR(first_exit({-1, 0}), 3.307, 1e-3);
}

TEST(DormandPrince5, OneStepOnALinearModeIsItsAmplificationMatrix) {
    // One free node between four fixed ones, no gravity: along x the damped mode ω² = 4k/m,
    // 2γ = 2c/m (zero rest length: the springs are linear; the dashpots of the links along y damp
    // x only to second order in the displacement).
    Scene s = test::seed_scene(false);
    s.trampolines[0].n = 3;
    s.gravity = 0;
    const double m = s.trampolines[0].node_mass, k = s.trampolines[0].stiffness, c = s.trampolines[0].damping;
    const ForceModel model(s);
    State state = initial_state(s);
    state.position.x[4] += 1e-6;  // small: the y dashpots' second-order share stays at 1e-12
    state.velocity.x[4] = 2e-4;
    const double dt = 1e-3, x0 = state.position.x[4] - initial_state(s).position.x[4], v0 = state.velocity.x[4];
    DormandPrince5 dp5;
    dp5.step(model, 0.0, state, dt);
    const Eigen::Vector2d expected = dp5.amplification({4 * k / m, 0, 2 * c / m}, dt) * Eigen::Vector2d(x0, v0);
    EXPECT_NEAR(state.position.x[4] - initial_state(s).position.x[4], expected[0], 1e-15);
    EXPECT_NEAR(state.velocity.x[4], expected[1], 1e-12);
}

}  // namespace
}  // namespace tramp
