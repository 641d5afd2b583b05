#include "model/integrators/stability.hpp"

#include "core/observables.hpp"
#include "model/integrators/integrator.hpp"
#include "model/model_engine.hpp"
#include "tests/support/test_scenes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <regex>

namespace tramp {
namespace {

const double kPi = 3.14159265358979323846;

TEST(Stability, BoundsOfTheSeedNetAreTheLaplacianOfItsLinksAndDashpots) {
    const Scene s = test::seed_scene(false);
    const ModeBounds b = mode_bounds(s, 3.0);
    // λmax of the 5 × 5 free nodes' Laplacian: 4 + 4·cos(π/6) = 7.4641.
    const double laplacian = 4 + 4 * std::cos(kPi / 6);
    EXPECT_NEAR(b.omega2_links, 500 * laplacian / 0.1, 1e-9);
    EXPECT_NEAR(b.damping, 10 * laplacian / 0.1, 1e-12);
    EXPECT_EQ(b.omega2_contact, 0);
    EXPECT_EQ(b.omega2_compression, 0);
}

TEST(Stability, TheLinkBoundIsTheLargestEigenvalueOfTheFreeNodesLaplacian) {
    // For n = 3 one free node has four fixed neighbours (4·k/m); for n = 4 each of the four free
    // nodes has two free ones (the 2 × 2 Laplacian's largest eigenvalue is 6).
    for (const auto& [n, expected] :
         std::vector<std::pair<int, double>>{{3, 4.0}, {4, 6.0}, {5, 4 + 4 * std::cos(kPi / 4)}}) {
        Scene s = test::seed_scene(false);
        s.trampolines[0].n = n;
        EXPECT_NEAR(mode_bounds(s).omega2_links, 500 * expected / 0.1, 1e-9) << n;
    }
}

TEST(Stability, RestLengthAboveTheSpacingAddsACompressedTangent) {
    Scene s = test::seed_scene(false);
    s.trampolines[0].rest_length = 1.2;  // |1 − L0/L| = 0.2 at the flat length: ‖K_link‖ stays k
    const ModeBounds b = mode_bounds(s);
    EXPECT_NEAR(b.omega2_links, 500 * (4 + 4 * std::cos(kPi / 6)) / 0.1, 1e-9);
    EXPECT_NEAR(b.omega2_compression, 0.2 * 500 * (4 + 4 * std::cos(kPi / 6)) / 0.1, 1e-9);
    s.trampolines[0].rest_length = 3.0;  // |1 − 3| = 2: the transverse tangent dominates
    EXPECT_NEAR(mode_bounds(s).omega2_links, 2 * 500 * (4 + 4 * std::cos(kPi / 6)) / 0.1, 1e-9);
}

// The most lattice points in a closed disk, by brute force over a fine grid of centres.
int brute_force_count(double rho) {
    int most = 0;
    constexpr int kSteps = 200;
    for (int a = 0; a <= kSteps; ++a)
        for (int b = 0; b <= a; ++b) {
            const double cx = 0.5 * a / kSteps, cy = 0.5 * b / kSteps;
            int count = 0;
            const int reach = static_cast<int>(rho) + 2;
            for (int i = -reach; i <= reach; ++i)
                for (int j = -reach; j <= reach; ++j)
                    if ((i - cx) * (i - cx) + (j - cy) * (j - cy) <= rho * rho * (1 + 1e-12)) ++count;
            most = std::max(most, count);
        }
    return most;
}

TEST(Stability, NodesUnderTheBallAreTheMostLatticePointsOfADisk) {
    TrampolineSpec t;  // 7 × 7 at 1 m
    EXPECT_EQ(nodes_within_radius(t, 0.3), 1);
    EXPECT_EQ(nodes_within_radius(t, 1.0), 5);
    EXPECT_EQ(nodes_within_radius(t, 2.0), 14);  // 14, not the 13 around a node: centre (0.34, 0.11)
    // The exact count is at least what any sampled centre finds (a brute force on a finer grid of
    // centres may miss the best one, never exceed it).
    for (double rho : {0.5, 0.71, 1.3, 1.5, 2.2, 2.9, 3.3})
        EXPECT_GE(nodes_within_radius(t, rho), std::min(49, brute_force_count(rho))) << rho;
    t.n = 3;  // nine nodes in all
    EXPECT_EQ(nodes_within_radius(t, 5.0), 9);
}

TEST(Stability, WithABallTheContactAddsTheBallHeldByEveryNodeUnderIt) {
    const Scene s = test::seed_scene(true);
    const ModeBounds b = mode_bounds(s, 3.0);
    ASSERT_TRUE(b.contact_reachable);
    EXPECT_EQ(b.contact_nodes, 14);
    EXPECT_NEAR(b.omega2_contact, 1e5 * (1 / 0.1 + 14 / 1.0), 1e-6);
    EXPECT_NEAR(b.omega2_contact_pair, 1e5 * (1 / 0.1 + 1 / 1.0), 1e-6);
}

TEST(Stability, ABallThatCannotReachANetWithinTheRunDoesNotShrinkDt) {
    Scene s = test::seed_scene(true);
    s.ball->position.z() = 1000;  // falls 44 m in 3 s
    s.ball->contact_stiffness = 1e9;
    const auto integrator = make_integrator("symplectic_euler");
    EXPECT_FALSE(ball_can_reach_a_net(s, 3.0));
    EXPECT_EQ(integrator->dt_limit(s, 3.0), integrator->dt_limit(test::seed_scene(false), 3.0));
    EXPECT_NO_THROW(require_stable_dt(s, 1e-3, 3.0, *integrator));
    // In 15 s it falls 1100 m, through the net's plane: the contact counts again.
    EXPECT_TRUE(ball_can_reach_a_net(s, 15.0));
    EXPECT_THROW(require_stable_dt(s, 1e-3, 15.0, *integrator), StabilityRefusal);
    // Thrown upwards, or held until after the run, it never comes down to the net.
    s.ball->position.z() = 10;
    s.ball->velocity.z() = 100;
    EXPECT_FALSE(ball_can_reach_a_net(s, 3.0));
    s.ball->velocity.z() = 0;
    s.ball->release_time = 5;
    EXPECT_FALSE(ball_can_reach_a_net(s, 3.0));
    EXPECT_TRUE(ball_can_reach_a_net(s, 7.0));
    // Beside the net and falling past it: 3 m clear of its edge, radius 2.
    s = test::seed_scene(true);
    s.ball->position.x() = 3 + 2 + 3;
    EXPECT_FALSE(ball_can_reach_a_net(s, 10.0));
    s.ball->position.x() = 3 + 2 - 0.1;  // overlaps the edge's column
    EXPECT_TRUE(ball_can_reach_a_net(s, 10.0));
}

TEST(Stability, TheExcursionBoundHoldsTheNetsOwnMotion) {
    // The seed net falling from flat under its own weight: its largest node displacement over 3 s
    // (about twice the 5 mm static sag) stays within the bound, and the bound is not absurd.
    for (double rest_length : {0.0, 0.5, 1.2}) {
        Scene s = test::seed_scene(false);
        s.trampolines[0].rest_length = rest_length;
        const double bound = node_excursion_bound(s.trampolines[0], s.gravity);
        ModelEngine engine(s, test::run_with_dt(1e-3));
        const NodeArrays flat = flat_positions(s);
        double largest = 0;
        for (int k = 0; k < 3000; ++k) {
            engine.step();
            for (int i = 0; i < flat.size(); ++i)
                largest = std::max(largest, (engine.state().position.at(i) - flat.at(i)).norm());
        }
        EXPECT_GE(bound, largest) << rest_length;
        EXPECT_LT(bound, 50.0) << rest_length;
    }
    TrampolineSpec limp;
    limp.stiffness = 0;
    EXPECT_EQ(node_excursion_bound(limp, 9.8), INFINITY);
}

TEST(Stability, DtAboveTheEstimateIsRefusedWithTheEstimateAndADtThatWorks) {
    Scene s = test::seed_scene(true);
    s.ball->contact_stiffness = 1e6;
    const double limit = make_integrator("symplectic_euler")->dt_limit(s, 3.0);
    try {
        ModelEngine engine(s, test::run_with_dt(1.01 * limit));
        FAIL() << "dt above the estimate was accepted";
    } catch (const StabilityRefusal& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("exceeds the stability estimate"), std::string::npos) << message;
        EXPECT_NE(message.find("damping"), std::string::npos) << message;
        EXPECT_NE(message.find("use dt <="), std::string::npos) << message;
        EXPECT_EQ(message.find('\n'), std::string::npos) << message;
        const double suggested = std::stod(message.substr(message.find("use dt <=") + 10));
        EXPECT_LE(suggested, 0.9 * limit);
        EXPECT_GT(suggested, 0.4 * limit);
    }
    EXPECT_NO_THROW(ModelEngine(s, test::run_with_dt(0.99 * limit)));
}

TEST(Stability, TheDashpotsShrinkTheEstimate) {
    // The seed net without a ball: ω·dt < 2 alone would allow 2/193 = 0.0104 s; with its dashpots
    // (Γ = 746 1/s) symplectic Euler needs Ω²dt² + 2Γdt < 4, dt < 0.00252 s. At 0.006 s the net
    // blows up ("at t = 1.536 s the energy ran away").
    const Scene s = test::seed_scene(false);
    const double limit = make_integrator("symplectic_euler")->dt_limit(s, 3.0);
    EXPECT_NEAR(limit, 4 / (746.41016 + std::sqrt(746.41016 * 746.41016 + 4 * 37320.508)), 1e-8);
    EXPECT_LT(limit, 0.0026);
    EXPECT_THROW(ModelEngine(s, test::run_with_dt(6e-3)), StabilityRefusal);
}

TEST(Stability, AStiffnessThatOverflowsTheEstimateSuggestsNoDt) {
    // 1e308 N/m overflows Ω² to infinity: the estimate is 0 s, and the refusal must not suggest
    // "dt <= 0".
    Scene s = test::seed_scene(false);
    s.trampolines[0].stiffness = 1e308;
    for (const auto& name : integrator_names()) {
        RunSettings run = test::run_with_dt(1e-3);
        run.integrator = name;
        try {
            ModelEngine engine(s, run);
            if (name != "implicit_euler") FAIL() << name << ": an infinite omega_max was accepted";
        } catch (const StabilityRefusal& e) {
            const std::string message = e.what();
            EXPECT_EQ(message.find("use dt <="), std::string::npos) << message;
            EXPECT_NE(message.find("no dt > 0 is stable"), std::string::npos) << message;
            EXPECT_EQ(message.find('\n'), std::string::npos) << message;
        }
    }
}

TEST(Stability, DtSafelyBelowTheEstimateRunsWithBoundedEnergy) {
    Scene s = test::seed_scene(true);
    s.ball->contact_stiffness = 1e6;
    const double dt = 0.9 * make_integrator("symplectic_euler")->dt_limit(s, 3.0);
    ModelEngine engine(s, test::run_with_dt(dt));
    const double e0 = energy(s, engine.state()).total();
    for (long k = 0; k * dt < 3.0; ++k) engine.step();
    // Damped scene: the energy may wobble by O(ω·dt) of the vibration energy, never grow.
    EXPECT_LT(energy(s, engine.state()).total(), e0 * (1 + 1e-3));
}

// "node 24 of trampoline 2 (ix 3, iy 3)" → whether (ix, iy) is inside the net.
bool names_a_free_node(const std::string& message, const Scene& s) {
    const std::regex node(R"(node (\d+) of trampoline (\d+) \(ix (\d+), iy (\d+)\))");
    std::smatch m;
    if (!std::regex_search(message, m, node)) return false;
    const TrampolineSpec& t = s.trampolines.at(std::stoul(m[2]));
    return !t.is_boundary(std::stoi(m[3]), std::stoi(m[4]));
}

TEST(Stability, ABlowUpNamesTheTimeAndTheFreeNodeThatDivergedFirst) {
    // Three untuned nets. The message names a free node, never a fixed one such as "node 0 of
    // trampoline 0" (a fixed corner, whose inverse mass 0 times an infinite force is NaN). 3× the
    // estimate grows over a few hundred steps (caught by the energy check); 40× goes non-finite
    // within the first 16.
    Scene s = test::seed_scene(false);
    s.trampolines.resize(3, s.trampolines[0]);
    s.trampolines[1].translation = Vec3(0, 10, 0);
    s.trampolines[2].translation = Vec3(0, -10, 0);
    s.trampolines[2].stiffness = 800;
    for (double factor : {3.0, 40.0}) {
        RunSettings run = test::run_with_dt(factor * make_integrator("symplectic_euler")->dt_limit(s));
        run.enforce_stability_estimate = false;  // let it run to see the guard catch it
        ModelEngine engine(s, run);
        try {
            for (int k = 0; k < 100000; ++k) engine.step();
            FAIL() << "an unstable run was not stopped";
        } catch (const SimulationError& e) {
            const std::string message = e.what();
            EXPECT_NE(message.find("at t = "), std::string::npos) << message;
            EXPECT_GT(e.time(), 0) << message;
            EXPECT_TRUE(names_a_free_node(message, s)) << message;
            EXPECT_NE(message.find("likely cause"), std::string::npos) << message;
            EXPECT_NE(message.find("estimate"), std::string::npos) << message;
            EXPECT_EQ(message.find('\n'), std::string::npos) << message;
        }
    }
}

TEST(Stability, NonPositiveDtIsRefused) {
    EXPECT_THROW(ModelEngine(test::seed_scene(false), test::run_with_dt(0.0)), std::invalid_argument);
    EXPECT_THROW(ModelEngine(test::seed_scene(false), test::run_with_dt(-1e-3)), std::invalid_argument);
}

}  // namespace
}  // namespace tramp
