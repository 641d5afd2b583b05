// Each one-step map against the closed form docs/engines.md derives for it, and against the exact
// rotation of the mode at the scheme's order.
#include "modal/step_map.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace tramp {
namespace {

// (ω, h) of a mode a case resolves: ω·h = 0.3, inside every scheme's stability region.
constexpr double kOmega = 30.0, kStep = 0.01;

// A's entries are O(1) sums of a few terms: 1e-14 is a few ulps of round-off.
constexpr double kRoundOff = 1e-14;

// exp(h·[[0, 1], [−ω², 0]]): the exact step.
Eigen::Matrix2d rotation(double omega, double h) {
    Eigen::Matrix2d r;
    r << std::cos(omega * h), std::sin(omega * h) / omega, -omega * std::sin(omega * h), std::cos(omega * h);
    return r;
}

// Σ_{k≤order} (hJ)ᵏ/k! (+ extra·(hJ)⁶), the matrix of an explicit Runge–Kutta step on y' = J·y.
Eigen::Matrix2d polynomial(double omega2, double h, int order, double sixth) {
    Eigen::Matrix2d j;
    j << 0, 1, -omega2, 0;
    Eigen::Matrix2d term = Eigen::Matrix2d::Identity(), sum = term;
    for (int k = 1; k <= 6; ++k) {
        term = term * (h * j) / k;
        if (k <= order) sum += term;
        if (k == 6) sum += term * (720.0 * sixth);
    }
    return sum;
}

TEST(StepMap, SymplecticEulerIsTheDocumentedMatrix) {
    const double w2 = kOmega * kOmega, h = kStep;
    Eigen::Matrix2d expected;
    expected << 1 - w2 * h * h, h, -w2 * h, 1;
    EXPECT_LT((one_step(ModalScheme::symplectic_euler, w2, 0, h).A - expected).norm(), kRoundOff);
}

TEST(StepMap, VelocityVerletIsTheDocumentedMatrix) {
    const double w2 = kOmega * kOmega, h = kStep, x = w2 * h * h;
    Eigen::Matrix2d expected;
    expected << 1 - x / 2, h, -w2 * h * (1 - x / 4), 1 - x / 2;
    EXPECT_LT((one_step(ModalScheme::velocity_verlet, w2, 0, h).A - expected).norm(), kRoundOff * w2 * h);
}

TEST(StepMap, ImplicitEulerIsTheDocumentedMatrix) {
    const double w2 = kOmega * kOmega, h = kStep, d = 1 + w2 * h * h;
    Eigen::Matrix2d expected;
    expected << 1 - w2 * h * h / d, h / d, -w2 * h / d, 1 / d;
    EXPECT_LT((one_step(ModalScheme::implicit_euler, w2, 0, h).A - expected).norm(), kRoundOff);
}

TEST(StepMap, RungeKuttaStepsAreTheirStabilityPolynomials) {
    const double w2 = kOmega * kOmega, h = kStep;
    EXPECT_LT((one_step(ModalScheme::rk4, w2, 0, h).A - polynomial(w2, h, 4, 0)).norm(), kRoundOff * kOmega);
    // Dormand–Prince's fifth-order solution: Σ_{k≤5} zᵏ/k! + z⁶/600 (docs/integrators.md).
    EXPECT_LT((one_step(ModalScheme::dormand_prince5, w2, 0, h).A - polynomial(w2, h, 5, 1.0 / 600)).norm(),
              kRoundOff * kOmega);
}

TEST(StepMap, EachSchemeErrsPerStepAtItsOrderPlusOne) {
    // The one-step error against the rotation falls by 2^(p+1) when h halves; within 10% of it,
    // since the next term of the error series is h·ω smaller. Measured on (ω·q, q̇), where every
    // entry is a function of ω·h alone (A's lower-left entry carries ω² otherwise).
    const std::pair<ModalScheme, int> orders[] = {{ModalScheme::symplectic_euler, 1},
                                                  {ModalScheme::velocity_verlet, 2},
                                                  {ModalScheme::rk4, 4},
                                                  {ModalScheme::implicit_euler, 1},
                                                  {ModalScheme::dormand_prince5, 5}};
    const double w2 = kOmega * kOmega, h = 0.002;
    const Eigen::Matrix2d scale = Eigen::Vector2d(kOmega, 1).asDiagonal();
    const Eigen::Matrix2d unscale = Eigen::Vector2d(1 / kOmega, 1).asDiagonal();
    auto error = [&](ModalScheme scheme, double step) {
        return (scale * (one_step(scheme, w2, 0, step).A - rotation(kOmega, step)) * unscale).norm();
    };
    for (const auto& [scheme, order] : orders) {
        const double coarse = error(scheme, h), fine = error(scheme, h / 2);
        EXPECT_NEAR(std::log2(coarse / fine), order + 1, 0.1 * (order + 1)) << scheme_name(scheme);
    }
}

TEST(StepMap, TheConstantAccelerationIsTheFreeFlightOfEachScheme) {
    // At ω = 0 every scheme of order ≥ 2 is exact on a constant acceleration; the two first-order
    // ones take h·v' with the new velocity: q gains a·h², not a·h²/2.
    const double a = -9.8, h = kStep;
    for (ModalScheme s : {ModalScheme::velocity_verlet, ModalScheme::rk4, ModalScheme::dormand_prince5}) {
        const AffineStep step = one_step(s, 0.0, a, h);
        EXPECT_NEAR(step.b[0], 0.5 * a * h * h, 1e-15) << scheme_name(s);
        EXPECT_NEAR(step.b[1], a * h, 1e-15) << scheme_name(s);
    }
    for (ModalScheme s : {ModalScheme::symplectic_euler, ModalScheme::implicit_euler}) {
        const AffineStep step = one_step(s, 0.0, a, h);
        EXPECT_NEAR(step.b[0], a * h * h, 1e-15) << scheme_name(s);
        EXPECT_NEAR(step.b[1], a * h, 1e-15) << scheme_name(s);
    }
}

TEST(StepMap, TheContactSchemesMapToTheirStepWithoutContactAndSaySo) {
    EXPECT_EQ(modal_scheme("contact_substep")->scheme, ModalScheme::velocity_verlet);
    EXPECT_NE(modal_scheme("contact_substep")->note.find("velocity Verlet"), std::string_view::npos);
    EXPECT_EQ(modal_scheme("contact_events")->scheme, ModalScheme::dormand_prince5);
    EXPECT_TRUE(modal_scheme("rk4")->note.empty());
    EXPECT_FALSE(modal_scheme("leapfrog"));
}

}  // namespace
}  // namespace tramp
