// Engine `independent` on scenes whose answers are derived by hand from docs/physics.md and
// docs/metrics.md, none of them computed by another engine.
#include "independent/derivative.hpp"
#include "independent/independent_run.hpp"
#include "independent/measures.hpp"
#include "independent/net_layout.hpp"
#include "independent/observation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace tramp::independent {
namespace {

constexpr double kG = 9.8;  // m/s²

// A 3×3 net of spacing 1 m (its eight boundary nodes fixed) and a ball of radius 0.3 m above its
// corner node (1, 1, 0): no other node comes within the radius, so the ball meets one fixed node.
Scene corner_scene(double z0, double release_time = 0, Vec3 velocity = Vec3::Zero(), double damping = 10) {
    Scene scene;
    TrampolineSpec net;
    net.n = 3;
    net.damping = damping;
    scene.trampolines = {net};
    BallSpec ball;
    ball.radius = 0.3;
    ball.position = Vec3(1, 1, z0);
    ball.velocity = velocity;
    ball.release_time = release_time;
    scene.ball = ball;
    return scene;
}

double metric(const SingleRun& run, const std::string& name) {
    for (const NamedValue& m : run.metrics)
        if (m.name == name) return m.value;
    ADD_FAILURE() << name << " not measured";
    return NAN;
}

bool has_metric(const SingleRun& run, const std::string& name) {
    for (const NamedValue& m : run.metrics)
        if (m.name == name) return true;
    return false;
}

// The ball on a fixed node is a spring k_c under gravity: compression x obeys x'' = −ω²(x − δ),
// ω² = k_c/M, δ = M·g/k_c, entering at speed v; it leaves when x returns to 0, after
// (π + 2·atan(δ·ω/v))/ω. No dashpot acts on it, so it rises back to its start height.
TEST(IndependentPhysics, BallOnAFixedNodeBouncesLikeTheSpringItIs) {
    const double z0 = 2.0, k_c = 1e5, m = 1.0;
    const SingleRun run = run_once(corner_scene(z0), 2.0, kReportedTolerances);
    const double v = std::sqrt(2 * kG * (z0 - 0.3)), omega = std::sqrt(k_c / m), delta = m * kG / k_c;
    const double duration = (std::numbers::pi + 2 * std::atan(delta * omega / v)) / omega;
    // 1e-10 s: the instants are located to 1e-12 s; the rest is the integration's error at 1e-12.
    EXPECT_NEAR(metric(run, "contact_duration_1"), duration, 1e-10);
    EXPECT_NEAR(metric(run, "contact_duration_2"), duration, 1e-10);
    // 1e-9 m: the apex is located on the dense output where vz = 0, and the fall is exact.
    EXPECT_NEAR(metric(run, "apex_1"), z0, 1e-9);
    EXPECT_EQ(metric(run, "touch_1"), 0);
    EXPECT_EQ(metric(run, "max_contacts"), 1);
    EXPECT_EQ(metric(run, "passed_through"), 0);
}

// Held until 0.2 s and given vz = +3 m/s then, the ball rises first: that is the initial fall, no
// flight. After its bounce it reaches z0 + v²/(2g). The energy at t = 0 has the ball at rest, so
// the largest gain is the kinetic energy the release gives, M·v²/2, over E(0) = the links' Σ k·a²/2
// (12 links, L0 = 0) + M·g·z0 (the flat net is at z = 0). The net has no dashpots here, so it
// keeps its energy until the release.
TEST(IndependentPhysics, AHeldBallGetsItsVelocityAtItsRelease) {
    const double z0 = 1.0, vz = 3.0;
    const SingleRun run = run_once(corner_scene(z0, 0.2, Vec3(0, 0, vz), 0.0), 2.0, kReportedTolerances);
    EXPECT_NEAR(metric(run, "apex_1"), z0 + vz * vz / (2 * kG), 1e-9);
    const double e0 = 12 * 0.5 * 500 * 1.0 + 1.0 * kG * z0;
    // 1e-11: the integration's relative error at tolerance 1e-12 over the 3000 J of the links.
    EXPECT_NEAR(metric(run, "max_energy_gain"), 0.5 * vz * vz / e0, 1e-11);
}

// Two nets, the ball over the second only: its touches name trampoline 1.
TEST(IndependentPhysics, TouchNamesTheNetTouchedFirst) {
    Scene scene = corner_scene(2.0);
    TrampolineSpec far = scene.trampolines[0];
    far.translation = Vec3(10, 0, 0);
    scene.trampolines = {far, scene.trampolines[0]};
    const SingleRun run = run_once(scene, 0.8, kReportedTolerances);
    EXPECT_EQ(metric(run, "touch_1"), 1);
}

// A ball of radius 0.3 m through the centre of a 1 m cell touches nothing and passes behind it.
TEST(IndependentPhysics, ABallThroughACellPassesThrough) {
    Scene scene = corner_scene(1.0);
    scene.trampolines[0].n = 4;  // cell centres at (±0.5, ±0.5) and (±0.5, ±1.5)…
    scene.ball->position = Vec3(0.0, 0.0, 1.0);  // …and (0, 0) is one: the centre of a 4×4 net
    const SingleRun run = run_once(scene, 1.0, kReportedTolerances);
    EXPECT_EQ(metric(run, "passed_through"), 1);
    EXPECT_EQ(metric(run, "max_contacts"), 0);
    EXPECT_FALSE(has_metric(run, "touch_1"));
}

// The net's flat positions by docs/physics.md: Rx(θ)·(ix·a − h, iy·a − h, 0) + P.
TEST(IndependentPhysics, ARotatedTranslatedNetLiesWherePhysicsSays) {
    Scene scene;
    TrampolineSpec net;
    net.n = 3;
    net.spacing = 0.5;
    net.theta_x = 0.3;
    net.translation = Vec3(1, 2, 3);
    scene.trampolines = {net};
    const NetLayout layout = lay_out(scene);
    // Node (2, 0): u = 0.5, v = −0.5.
    const Vec3 expected(1 + 0.5, 2 - 0.5 * std::cos(0.3), 3 - 0.5 * std::sin(0.3));
    EXPECT_LT((layout.flat.col(2) - expected).norm(), 1e-15);
    EXPECT_EQ(layout.links.size(), 12u);
    EXPECT_EQ(layout.inverse_mass[4], 1.0 / net.node_mass);  // the centre node is free
    EXPECT_EQ(layout.inverse_mass[3], 0.0);
}

// The centre node of a flat net with L0 = 0, moved up by s: its four links of length √(a² + s²)
// pull it down by 4·k·s in all (T·s/L each, T = k·L), its weight adds m·g; a ball touching it
// from above by a depth d pushes it down by k_c·d.
TEST(IndependentPhysics, ForcesOnOneNodeAreTheLawsOfPhysicsMd) {
    Scene scene;
    TrampolineSpec net;
    net.n = 3;
    scene.trampolines = {net};
    BallSpec ball;
    ball.radius = 0.3;
    scene.ball = ball;
    const NetLayout layout = lay_out(scene);
    const StateLayout at{layout.nodes};
    StateVector y(at.size(), 0.0), dydt(at.size());
    for (int i = 0; i < layout.nodes; ++i)
        for (int k = 0; k < 3; ++k) y[3 * i + k] = layout.flat(k, i);
    const double s = 0.01, d = 0.05;
    y[3 * 4 + 2] = s;
    y[at.ball_offset() + 2] = s + 0.3 - d;
    Derivative f(layout, Ball{1.0, 0.3, 1e5}, kG);
    f.set_ball_free(true);
    f(y, dydt, 0);
    const double force_z = -4 * 500 * s - 0.1 * kG - 1e5 * d;
    EXPECT_NEAR(dydt[at.velocity_offset() + 3 * 4 + 2], force_z / 0.1, 1e-9);
    EXPECT_NEAR(dydt[at.ball_velocity_offset() + 2], 1e5 * d - kG, 1e-9);
    EXPECT_EQ(dydt[at.velocity_offset() + 2], 0.0);  // a fixed node does not accelerate
}

// A closed flight shorter than min_flight joins the contacts around it; an open one never does.
TEST(IndependentObservation, ChatterMergesIntoOneContact) {
    struct P {
        bool contact;
        double begin, end;
        bool open;
    };
    const std::vector<P> raw = {{true, 1.0, 1.1, false},  {false, 1.1, 1.13, false}, {true, 1.13, 1.2, false},
                                {false, 1.2, 2.0, false}, {true, 2.0, 2.01, false},  {false, 2.01, 2.02, true}};
    const auto merged = merge_chatter(raw);
    ASSERT_EQ(merged.size(), 4u);
    EXPECT_DOUBLE_EQ(merged[0].end, 1.2);
    EXPECT_TRUE(merged[3].open);
    // A flight of exactly min_flight is a flight.
    const auto kept = merge_chatter(std::vector<P>{{true, 0, 1, false}, {false, 1, 1 + kMinFlight, false}});
    EXPECT_EQ(kept.size(), 2u);
}

// nodes × seconds ≤ 3000: big_drop's 61×61 net for 0.6 s runs; one more node-second does not.
TEST(IndependentCost, RuleAdmitsBigDropAndRefusesMore) {
    Scene scene;
    TrampolineSpec net;
    net.n = 61;
    scene.trampolines = {net};
    EXPECT_EQ(cost_refusal(scene, "", 0.6), "");
    EXPECT_NE(cost_refusal(scene, "", kMostNodeSeconds / (61.0 * 61.0) * 1.001).find("node-seconds"),
              std::string::npos);
    EXPECT_NE(cost_refusal(scene, "", INFINITY).find("node-seconds"), std::string::npos) << "an unbounded run";
}

}  // namespace
}  // namespace tramp::independent
