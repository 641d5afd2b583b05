// Each integrator's stability condition (its header) against its amplification matrix, and the
// amplification matrix against the integrator's own step: a net with one free node is a damped
// oscillator, which must stay bounded just below the condition's dt and grow just above it.
#include "model/integrators/integrator.hpp"
#include "model/model_engine.hpp"
#include "tests/support/fixed_step_schemes.hpp"
#include "tests/support/test_scenes.hpp"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <cmath>

namespace tramp {
namespace {

double spectral_radius(const Eigen::Matrix2d& a) { return a.eigenvalues().cwiseAbs().maxCoeff(); }

ModeBounds bounds(double omega2_links, double omega2_contact, double omega2_contact_pair, double damping) {
    ModeBounds b;
    b.omega2_links = omega2_links;
    b.omega2_contact = omega2_contact;
    b.omega2_contact_pair = omega2_contact_pair;
    b.damping = damping;
    return b;
}

class IntegratorStability : public ::testing::TestWithParam<std::string> {};

TEST_P(IntegratorStability, TheStatedConditionIsTheAmplificationMatrixsAtTheWorstModeOfTheBox) {
    const auto integrator = make_integrator(GetParam());
    // The seed net's bounds with and without the contact, a dashpot-dominated net (hard_fine's
    // Γ·dt ≫ Ω·dt), a stiff one, and an undamped one.
    for (const ModeBounds& b : {bounds(37320, 0, 0, 746), bounds(37320, 2.4e6, 1.1e6, 746),
                                bounds(4.4e7, 2.6e7, 1.2e7, 26665), bounds(4e6, 0, 0, 50), bounds(4e4, 0, 0, 0)}) {
        const double stated = integrator->stable_dt(b);
        ASSERT_GT(stated, 0);
        // No limit (implicit_euler without dashpots or contact): every mode is stable at 10 s.
        const double limit = std::isfinite(stated) ? stated : 10.0;
        // Every mode of the box is stable at the limit (safe), scanned on a grid of the links' ω²,
        // the contact's ω² and 2γ ...
        constexpr int kGrid = 12;
        double tightest = INFINITY;
        for (int i = 0; i <= kGrid; ++i)
            for (int l = 0; l <= kGrid; ++l)
                for (int j = 0; j <= kGrid; ++j) {
                    const DampedMode mode{b.omega2_links * i / kGrid, b.omega2_contact * l / kGrid,
                                          b.damping * j / kGrid};
                    EXPECT_LE(spectral_radius(integrator->amplification(mode, limit)), 1 + 1e-9)
                        << GetParam() << " mode (" << mode.omega2_links << " + " << mode.omega2_contact << ", "
                        << mode.two_gamma << ")";
                    tightest = std::min(tightest, first_unstable_dt(*integrator, mode, 100 * limit));
                }
        // ... and some mode of it goes unstable within 0.5% above the limit (tight). The schemes
        // with a closed form are exact at the box's corner; rk4's boundary sampling is within 1e-3.
        // contact_substep keeps 0.01·Ω_c²/ω_p² of the bound 4 for its substeps in contact (≤ 0.6% of
        // dt here), which its amplification matrix on the links does not see: 2%.
        if (!std::isfinite(stated)) continue;
        const double slack = GetParam() == "contact_substep" ? 1.02 : 1.005;
        EXPECT_LE(tightest, slack * limit) << GetParam() << " is looser than its amplification matrix";
        EXPECT_GE(tightest, 0.9999 * limit) << GetParam();
    }
}

TEST_P(IntegratorStability, ItsStepFollowsItsAmplificationMatrix) {
    // One free node, four fixed neighbours at 1 m, no gravity: moving along x it is the damped
    // mode ω² = 4k/m, 2γ = 2c/m (the links along y stretch but do not damp x to first order).
    // implicit_euler treats the springs implicitly, which never limits it: its net has only
    // dashpots (ω² = 0), whose explicit step needs 2γ·dt < 2.
    const bool implicit = GetParam() == "implicit_euler";
    Scene s = test::seed_scene(false);
    s.trampolines[0].n = 3;
    s.trampolines[0].stiffness = implicit ? 0 : 500;
    s.gravity = 0;
    const double m = s.trampolines[0].node_mass, k = s.trampolines[0].stiffness, c = s.trampolines[0].damping;
    const DampedMode mode{4 * k / m, 0, 2 * c / m};
    const auto integrator = make_integrator(GetParam());
    const double threshold = first_unstable_dt(*integrator, mode, 1.0);
    // The centre node (index 4) displaced, or for the dashpot-only net pushed (its position is a
    // neutral mode, λ = 1: only the velocity decays or grows). The size of the mode after 4000 steps
    // over its start.
    auto growth = [&](double dt) {
        RunSettings run = test::run_with_dt(dt);
        run.integrator = GetParam();
        run.enforce_stability_estimate = false;
        ModelEngine engine(s, run);
        State& state = const_cast<State&>(engine.state());  // the engine owns it; nothing is cached yet
        if (implicit)
            state.velocity.x[4] = 1e-3;
        else
            state.position.x[4] = 1e-6;
        auto size = [&] {
            const State& now = engine.state();
            return implicit ? std::abs(now.velocity.x[4])
                            : std::abs(now.position.x[4]) + std::abs(now.velocity.x[4]) * dt;
        };
        const double start = size();
        try {
            for (int step = 0; step < 4000; ++step) engine.step();
        } catch (const SimulationError&) {
            return double(INFINITY);  // grew until the guard stopped it
        }
        return size() / start;
    };
    // Just below: the mode decays (|λ| < 1 at 0.98·threshold: a factor of at most 1 per step).
    EXPECT_LT(growth(0.98 * threshold), 1.0) << GetParam() << " at 0.98 × " << threshold;
    // Just above: |λ| > 1, so 4000 steps grow it by orders of magnitude.
    EXPECT_GT(growth(1.02 * threshold), 1e3) << GetParam() << " at 1.02 × " << threshold;
}

INSTANTIATE_TEST_SUITE_P(Each, IntegratorStability, ::testing::ValuesIn(test::fixed_step_schemes()),
                         [](const auto& info) { return info.param; });

TEST(IntegratorStabilityCondition, SymplecticEulerOnADampedModeIsOmegaSquaredDtSquaredPlusTwoTwoGammaDtBelowFour) {
    // The closed form of the header: ω = 100 rad/s, 2γ = 50 1/s → dt = 4/(50 + √(2500 + 4·1e4)).
    const auto se = make_integrator("symplectic_euler");
    const double dt = 4 / (50 + std::sqrt(2500 + 4e4));
    EXPECT_NEAR(se->stable_dt(bounds(1e4, 0, 0, 50)), dt, 1e-15);
    EXPECT_NEAR(1e4 * dt * dt + 2 * 50 * dt, 4, 1e-12);
    EXPECT_NEAR(first_unstable_dt(*se, {1e4, 0, 50}, 1.0), dt, 1e-9 * dt);
    // Without dashpots the familiar ω·dt < 2; rk4's imaginary-axis extent 2√2.
    EXPECT_NEAR(se->stable_dt(bounds(1e4, 0, 0, 0)), 0.02, 1e-15);
    EXPECT_NEAR(make_integrator("rk4")->stable_dt(bounds(1e4, 0, 0, 0)), 0.02 * std::sqrt(2.0), 1e-7);
}

}  // namespace
}  // namespace tramp
