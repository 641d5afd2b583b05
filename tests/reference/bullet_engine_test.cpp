// Pins both Bullet engines' mapping of docs/physics.md and the traps of docs/engines.md (Bullet) that
// would make Bullet silently wrong: rest lengths reset on the first step, forces merged or
// doubled by their type, an applied force counted twice, Bullet's contact left on in engine
// `bullet`, the ball falling through the net or through fixed nodes in `bullet_native`.
#include "reference/bullet_engine.hpp"

#include "core/observables.hpp"
#include "tests/support/test_scenes.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <ostream>
#include <stdexcept>

namespace tramp {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

using test::seed_scene;  // the seed net and ball (tests/support/test_scenes.hpp)

double largest_node_speed(const State& state) {
    double speed = 0;
    for (int i = 0; i < state.velocity.size(); ++i) speed = std::max(speed, state.velocity.at(i).norm());
    return speed;
}

// Both engines, for the tests of what they share (net, ball, release, relaxation).
struct EngineKind {
    const char* name;
    std::function<std::unique_ptr<Engine>(const Scene&, const RunSettings&)> make;
};

const EngineKind kPenalty{"bullet", [](const Scene& s, const RunSettings& r) { return make_bullet_engine(s, r); }};
const EngineKind kNative{"bullet_native",
                         [](const Scene& s, const RunSettings& r) { return make_bullet_native_engine(s, r); }};

void PrintTo(const EngineKind& kind, std::ostream* os) { *os << kind.name; }

class BothEngines : public ::testing::TestWithParam<EngineKind> {};

INSTANTIATE_TEST_SUITE_P(Bullet, BothEngines, ::testing::Values(kPenalty, kNative),
                         [](const ::testing::TestParamInfo<EngineKind>& info) { return std::string(info.param.name); });

TEST(BulletEngine, ReportsVersionAndNames) {
    EXPECT_EQ(bullet_version(), "Bullet 3.24 (float64)");
    EXPECT_EQ(make_bullet_engine(seed_scene(false), RunSettings{})->name(), "bullet");
    EXPECT_EQ(make_bullet_native_engine(seed_scene(false), RunSettings{})->name(), "bullet_native");
}

// Trap: the first step calls updateConstants(), which sets every rest length to the current
// length (rest 0 would become the spacing 1 m, rest 0.5 likewise). Bullet writes m_rl nowhere
// else, so a pinned rest length must survive bit for bit: exact comparison.
TEST_P(BothEngines, LinkRestLengthSurvivesStepping) {
    for (double rest_length : {0.0, 0.5}) {
        Scene scene = seed_scene(true);
        scene.trampolines[0].rest_length = rest_length;
        auto engine = GetParam().make(scene, RunSettings{});
        const int links = scene.trampolines[0].link_count();  // 2n(n−1) = 84 four-neighbour links
        ASSERT_EQ(static_cast<int>(introspect_bullet_engine(*engine).link_rest_length.size()), links);
        for (int step = 1; step <= 100; ++step) {
            engine->step();
            if (step != 1 && step != 100) continue;
            for (double l0 : introspect_bullet_engine(*engine).link_rest_length)
                ASSERT_EQ(l0, rest_length) << "rest_length " << rest_length << " after step " << step;
        }
    }
}

// Boundary nodes are fixed (inverse mass 0); interior nodes have 1/node_mass, which Bullet
// computes as 1/m in double precision, the same operation as here: exact up to the last bit.
TEST_P(BothEngines, BoundaryNodesFixedInteriorNodesHaveNodeMass) {
    Scene scene = seed_scene(false);
    scene.trampolines[0].node_mass = 0.3;
    auto engine = GetParam().make(scene, RunSettings{});
    const auto inverse_mass = introspect_bullet_engine(*engine).node_inverse_mass;
    const TrampolineSpec& t = scene.trampolines[0];
    ASSERT_EQ(static_cast<int>(inverse_mass.size()), t.node_count());
    for (int iy = 0; iy < t.n; ++iy)
        for (int ix = 0; ix < t.n; ++ix)
            EXPECT_DOUBLE_EQ(inverse_mass[ix + t.n * iy], t.is_boundary(ix, iy) ? 0.0 : 1.0 / t.node_mass)
                << "node (" << ix << ", " << iy << ")";
}

// Layout and index mapping: Bullet's node ix + n·iy sits at TrampolineSpec::flat_position for a
// rotated, translated plate whose spacing is not 1 (the seed's centring bug shows only then),
// and the second trampoline starts at Scene::node_offset(1). The positions are handed to Bullet
// as they are, so they must come back to within one rounding (4 eps of the coordinate).
TEST_P(BothEngines, InitialNodesAtSpecFlatPositions) {
    Scene scene;
    TrampolineSpec a;
    a.n = 4;
    a.spacing = 0.5;
    a.theta_x = 0.3;
    a.translation = Vec3(1.0, -2.0, 3.0);
    TrampolineSpec b = a;
    b.n = 5;
    b.theta_x = -0.7;
    b.translation = Vec3(-20.0, 5.0, 1.0);
    scene.trampolines = {a, b};
    auto engine = GetParam().make(scene, RunSettings{});
    const State& state = engine->state();
    EXPECT_EQ(state.time, 0.0);
    ASSERT_EQ(state.position.size(), scene.total_nodes());
    for (int t = 0; t < 2; ++t) {
        const TrampolineSpec& spec = scene.trampolines[t];
        for (int iy = 0; iy < spec.n; ++iy)
            for (int ix = 0; ix < spec.n; ++ix) {
                const int i = scene.node_offset(t) + ix + spec.n * iy;
                const Vec3 expected = spec.flat_position(ix, iy);
                EXPECT_LE((state.position.at(i) - expected).norm(), 4 * kEps * expected.norm())
                    << "trampoline " << t << " node (" << ix << ", " << iy << ")";
                EXPECT_EQ(state.velocity.at(i).norm(), 0.0);
            }
    }
    // After some steps the boundary (fixed) nodes have not moved and interior ones have:
    // the fixed set in Bullet is the spec's boundary in the spec's numbering.
    for (int k = 0; k < 20; ++k) engine->step();
    for (int t = 0; t < 2; ++t) {
        const TrampolineSpec& spec = scene.trampolines[t];
        for (int iy = 0; iy < spec.n; ++iy)
            for (int ix = 0; ix < spec.n; ++ix) {
                const int i = scene.node_offset(t) + ix + spec.n * iy;
                const double moved = (engine->state().position.at(i) - spec.flat_position(ix, iy)).norm();
                if (spec.is_boundary(ix, iy))
                    EXPECT_EQ(moved, 0.0) << "fixed node (" << ix << ", " << iy << ") moved";
                else
                    EXPECT_GT(moved, 1e-6) << "free node (" << ix << ", " << iy << ") did not move";
            }
    }
}

// Trap: world->addForce() merges forces of one type, so a second trampoline would silently get
// the first one's stiffness and damping (and in engine `bullet` its dashpot). Trampoline 1
// (stiff, lightly damped, far away) must move as it does alone: the nets do not interact.
// Not bit for bit in bullet_native: Bullet solves the implicit link damping of all nets in one
// conjugate-residual solve, which stops at a tolerance on the joint residual, so the nets are
// coupled at that tolerance (measured 4.5e-11 m after 200 steps). 1e-9 m is far below the
// millimetres by which a merged stiffness (5000 → 500 N/m) or damping would move these nodes.
TEST_P(BothEngines, EachTrampolineKeepsItsOwnStiffnessAndDamping) {
    TrampolineSpec soft;
    TrampolineSpec stiff;
    stiff.stiffness = 5000.0;
    stiff.damping = 1.0;
    stiff.translation = Vec3(50.0, 0.0, 0.0);
    Scene both;
    both.trampolines = {soft, stiff};
    Scene alone;
    alone.trampolines = {stiff};
    auto together = GetParam().make(both, RunSettings{});
    auto single = GetParam().make(alone, RunSettings{});
    for (int k = 0; k < 200; ++k) {
        together->step();
        single->step();
    }
    const int offset = both.node_offset(1);
    double largest_difference = 0;
    for (int i = 0; i < stiff.node_count(); ++i)
        largest_difference = std::max(
            largest_difference, (together->state().position.at(offset + i) - single->state().position.at(i)).norm());
    EXPECT_LT(largest_difference, 1e-9);
    // And the stiff net sags less than the soft one (a merged force would make them equal).
    const double soft_sag = -normal_displacement(both, together->state(), 0).minCoeff();
    const double stiff_sag = -normal_displacement(both, together->state(), 1).minCoeff();
    EXPECT_LT(stiff_sag, 0.5 * soft_sag);
}

// Bullet integrates a free rigid body by semi-implicit Euler (gravity into the velocity first,
// then the position with the new velocity), like our symplectic_euler:
// v_k = −g·dt·k, z_k = z0 − g·dt²·k(k+1)/2. The trampoline is 100 m away, far outside the
// ball's reach. Tolerance: each step rounds z once (≤ eps·|z| ≈ 1.6e-15 m) and v once, so 3000
// steps stay below 3000·4·eps·max|z| (≈ 1.0e-11 m for |z| ≤ 37 m); the measured drift is 9e-13 m.
// Explicit Euler (z_k = z0 − g·dt²·k(k−1)/2) would differ by g·dt²·k = 0.029 m at k = 3000.
TEST_P(BothEngines, FreeFallIsSemiImplicitEuler) {
    Scene scene = seed_scene(true);
    scene.trampolines[0].translation = Vec3(100.0, 0.0, 0.0);
    RunSettings run;
    auto engine = GetParam().make(scene, run);
    const double g = scene.gravity, dt = run.dt, z0 = scene.ball->position.z();
    for (int k = 1; k <= 3000; ++k) {
        engine->step();
        const State& s = engine->state();
        const double z = z0 - g * dt * dt * k * (k + 1) / 2.0;
        const double tolerance = k * 4 * kEps * std::max(std::abs(z), z0);
        ASSERT_NEAR(s.ball_position.z(), z, tolerance) << "step " << k;
        ASSERT_NEAR(s.ball_velocity.z(), -g * dt * k, k * 4 * kEps * g * dt * k) << "step " << k;
        ASSERT_EQ(s.ball_position.x(), 0.0);
        ASSERT_EQ(s.ball_position.y(), 0.0);
        ASSERT_DOUBLE_EQ(s.time, k * dt);
    }
}

// Dropped from z = 7 m onto the seed net, the ball (radius 2 m) must stay above z = −1.5 m: a
// ball caught by the net bottoms out near z = 1.7 m (net sag ≈ 0.27 m), one that falls through
// is in free fall and reaches z ≈ −37 m by t = 3 s, and −1.5 m is far from both. It must then
// rise above z = 4.5 m: the first apex is 5.50 m (bullet, the seed scheme's overshoot at this
// dt) and 5.09 m (bullet_native); a ball that merely stopped stays below ~1.9 m.
TEST_P(BothEngines, DroppedBallBouncesOffSeedNet) {
    const Scene scene = seed_scene(true);
    auto engine = GetParam().make(scene, RunSettings{});
    double lowest = std::numeric_limits<double>::infinity();
    double highest_after_lowest = -std::numeric_limits<double>::infinity();
    bool touched = false;
    for (int k = 0; k < 3000; ++k) {
        engine->step();
        const State& s = engine->state();
        touched = touched || engine->contacts().nodes > 0;
        if (s.ball_position.z() < lowest) {
            lowest = s.ball_position.z();
            highest_after_lowest = lowest;
        }
        highest_after_lowest = std::max(highest_after_lowest, s.ball_position.z());
    }
    EXPECT_TRUE(touched) << "contacts() never saw the ball touch a node";
    EXPECT_GT(lowest, -1.5);
    EXPECT_GT(highest_after_lowest, 4.5);
}

// A ball released at t = 0 (release_time 0) moves on the very first step: the release test is
// t ≥ release_time − 1e-9·dt, evaluated before the step.
TEST_P(BothEngines, BallReleasedAtTimeZeroMovesOnFirstStep) {
    auto engine = GetParam().make(seed_scene(true), RunSettings{});
    engine->step();
    EXPECT_LT(engine->state().ball_velocity.z(), 0.0);
}

TEST_P(BothEngines, ReleaseBallNowReleasesEarly) {
    Scene scene = seed_scene(true);
    scene.ball->release_time = 10.0;
    auto engine = GetParam().make(scene, RunSettings{});
    engine->step();
    EXPECT_EQ(engine->state().ball_position, scene.ball->position);
    EXPECT_FALSE(introspect_bullet_engine(*engine).ball_is_dynamic);
    engine->release_ball_now();
    engine->step();
    EXPECT_TRUE(introspect_bullet_engine(*engine).ball_is_dynamic);
    EXPECT_LT(engine->state().ball_position.z(), scene.ball->position.z());
}

TEST_P(BothEngines, RemoveKineticEnergyZeroesEveryVelocity) {
    const Scene scene = seed_scene(true);
    auto engine = GetParam().make(scene, RunSettings{});
    for (int k = 0; k < 1050; ++k) engine->step();  // the ball is in the net by now
    ASSERT_GT(largest_node_speed(engine->state()), 0.1);
    ASSERT_GT(engine->state().ball_velocity.norm(), 0.1);
    engine->remove_kinetic_energy();
    EXPECT_EQ(largest_node_speed(engine->state()), 0.0);
    EXPECT_EQ(engine->state().ball_velocity.norm(), 0.0);
    EXPECT_EQ(energy(scene, engine->state()).kinetic, 0.0);
}

// Rest sag of the seed net without ball, relaxed by kinetic damping (remove all kinetic energy
// whenever it drops below the previous step's, stop once the largest node speed after a step
// is below 1e-9 m/s). The equilibrium is the direct linear solve's −0.0050885 m quoted in
// docs/engines.md; 0.1% is far above the relaxation's residual error (speeds < 1e-9 m/s leave
// displacements converged to ~1e-9 m) and far below the 1 m-spacing sag's sensitivity to a
// wrong rest length (rest length = spacing gives a sag orders of magnitude larger). (The
// validation checks hold `bullet`'s static metrics to `exact` within 1e-6.)
TEST_P(BothEngines, RestSagMatchesLinearSolve) {
    const Scene scene = seed_scene(false);
    auto engine = GetParam().make(scene, RunSettings{});
    double previous_kinetic = 0;
    int steps = 0;
    for (; steps < 100000; ++steps) {
        engine->step();
        const bool settled = largest_node_speed(engine->state()) < 1e-9;
        double kinetic = energy(scene, engine->state()).kinetic;
        if (kinetic < previous_kinetic) {
            engine->remove_kinetic_energy();
            kinetic = 0;
        }
        previous_kinetic = kinetic;
        if (settled) break;
    }
    ASSERT_LT(steps, 100000) << "did not settle";
    const double sag = normal_displacement(scene, engine->state(), 0).minCoeff();
    EXPECT_NEAR(sag, -0.0050885, 0.001 * 0.0050885);
}

TEST_P(BothEngines, RejectsInvalidScenes) {
    Scene bad = seed_scene(false);
    bad.trampolines[0].node_mass = 0;
    EXPECT_THROW(GetParam().make(bad, RunSettings{}), std::invalid_argument);
    RunSettings no_time;
    no_time.dt = 0;
    EXPECT_THROW(GetParam().make(seed_scene(false), no_time), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
// Engine `bullet`: the penalty ball through Bullet's force API.

// The penalty law of docs/physics.md, written once more for the tests: the force on a node at X from the ball at C.
Vec3 penalty_on_node(const Vec3& X, const Vec3& C, double radius, double k) {
    const double d = (X - C).norm();
    return d <= radius && d > 0 ? Vec3(k * (radius - d) * (X - C) / d) : Vec3::Zero();
}

// The type of every force in the deformable solver's list, from Bullet's enum
// btDeformableLagrangianForceType (reference/bullet_forces.hpp).
constexpr int kGravityType = 1, kMassSpringType = 2, kMousePickingType = 6;

// Trap: world->addForce merges a force into one already listed with the same type: typed as
// gravity or mass spring, the penalty force is silently dropped; typed as mouse picking it is
// integrated twice. Two trampolines, the ball held pressed 5 cm into the centre node of the
// SECOND one (so the force must be registered on every net, not only the first), dt = 1e-3.
// After one step every free node's velocity is dt/m·(gravity + springs + dashpot + contact)
// from the state at t = 0; the same scene with the ball far away gives the same minus contact,
// so the difference must be dt/m times the law's force on the centre node, k_c·0.05 m = 5000 N,
// i.e. 50 m/s, to round-off (4 eps of 50 m/s: 4.4e-14; bound 1e-13). Dropped it would be 0,
// doubled 100 m/s. Every other node must be untouched by the contact (bound 1e-13 as well,
// measured exactly 0).
TEST(BulletPenalty, ForceRegisteredOnceOnEveryNetWithItsOwnType) {
    Scene pressed;
    TrampolineSpec first;
    TrampolineSpec second;
    second.translation = Vec3(20.0, 0.0, 0.0);
    pressed.trampolines = {first, second};
    pressed.ball = BallSpec{};
    pressed.ball->release_time = 1e9;  // held
    pressed.ball->position = Vec3(20.0, 0.0, pressed.ball->radius - 0.05);
    Scene far = pressed;
    far.ball->position = Vec3(-50.0, 0.0, 10.0);
    const RunSettings run;
    auto with_contact = make_bullet_engine(pressed, run);
    auto without = make_bullet_engine(far, run);

    const BulletIntrospection before = introspect_bullet_engine(*with_contact);
    // gravity (shared), a mass spring per net, an explicit dashpot per net, one penalty force.
    ASSERT_EQ(before.force_types.size(), 1u + 2u + 2u + 1u);
    EXPECT_EQ(std::count(before.force_types.begin(), before.force_types.end(), kGravityType), 1);
    EXPECT_EQ(std::count(before.force_types.begin(), before.force_types.end(), kMassSpringType), 2);
    EXPECT_EQ(std::count(before.force_types.begin(), before.force_types.end(), kMousePickingType), 0);
    const int penalty_type = before.force_types.back();
    EXPECT_EQ(std::count(before.force_types.begin(), before.force_types.end(), penalty_type), 1);

    with_contact->step();
    without->step();
    const BulletIntrospection after = introspect_bullet_engine(*with_contact);
    EXPECT_EQ(after.penalty_force_calls, 1);  // Bullet asked for the explicit force once
    EXPECT_EQ(after.penalty_nodes, 1);
    const int centre = pressed.node_offset(1) + 3 + 7 * 3;
    const State& s0 = initial_state(pressed);
    const double m = second.node_mass;
    for (int i = 0; i < pressed.total_nodes(); ++i) {
        const Vec3 contact = with_contact->state().velocity.at(i) - without->state().velocity.at(i);
        const Vec3 expected = i == centre ? Vec3(run.dt / m *
                                                 penalty_on_node(s0.position.at(i), pressed.ball->position,
                                                                 pressed.ball->radius, pressed.ball->contact_stiffness))
                                          : Vec3::Zero();
        ASSERT_LE((contact - expected).norm(), 1e-13) << pressed.describe_node(i) << ": " << contact.transpose();
    }
    // Pushed down, away from the ball's centre above it.
    EXPECT_NEAR(with_contact->state().velocity.at(centre).z() - without->state().velocity.at(centre).z(),
                -run.dt / m * pressed.ball->contact_stiffness * 0.05, 1e-12);
    for (int k = 0; k < 9; ++k) with_contact->step();
    EXPECT_EQ(introspect_bullet_engine(*with_contact).penalty_force_calls, 10);  // once per step
}

// Trap: applyCentralForce is counted twice in this world (the rigid solver's write-back adds
// applied force·dt/M once more; a ball held up by exactly M·g rose at +g), so the ball's share
// goes in as a velocity kick. The ball, released at rest with its centre 5 cm below
// ball_radius above the flat seed net's centre node (the only node within reach), must after one
// step have v = dt·(k_c·0.05/M − g) = 4.9902 m/s up and z = z0 + dt·v (symplectic Euler), to
// round-off of a 5 m/s velocity (1e-13); counted twice it would be 9.99 m/s, without the kick
// −0.0098 m/s.
TEST(BulletPenalty, BallFeelsContactForceOnce) {
    Scene scene = seed_scene(true);
    scene.ball->position = Vec3(0.0, 0.0, scene.ball->radius - 0.05);
    const RunSettings run;
    auto engine = make_bullet_engine(scene, run);
    engine->step();
    const double vz = run.dt * (scene.ball->contact_stiffness * 0.05 / scene.ball->mass - scene.gravity);
    EXPECT_NEAR(engine->state().ball_velocity.z(), vz, 1e-13);
    EXPECT_NEAR(engine->state().ball_position.z(), scene.ball->position.z() + run.dt * vz, 1e-13);
    EXPECT_EQ(engine->state().ball_velocity.x(), 0.0);
    EXPECT_EQ(engine->state().ball_velocity.y(), 0.0);
}

// Fixed nodes push the ball back and never move. The ball released at rest 5 cm into the fixed
// corner node (−3, −3, 0) of the seed net, no free node within reach (the nearest is
// √(1 + 1.95²) = 2.19 m > 2 m away): one step gives the ball exactly the law's push from that
// node, k_c·0.05 m = 5000 N up, plus gravity (round-off of 5 m/s: bound 1e-13), and the node
// does not move.
// Then, dropped on the boundary (hard_boundary: ball at x = 3 m, the middle of an edge), the
// ball is thrown back up (measured to 5.63 m; a ball running through the boundary would not rise
// above its ~2 m contact height again; bound 3.5 m) while no fixed node moves by a bit.
TEST(BulletPenalty, FixedNodesPushTheBallAndNeverMove) {
    Scene corner = seed_scene(true);
    const Vec3 node(-3.0, -3.0, 0.0);
    corner.ball->position = node + Vec3(0.0, 0.0, corner.ball->radius - 0.05);
    const RunSettings run;
    auto engine = make_bullet_engine(corner, run);
    engine->step();
    const Vec3 push =
        -penalty_on_node(node, corner.ball->position, corner.ball->radius, corner.ball->contact_stiffness);
    const Vec3 v = run.dt * (push / corner.ball->mass - Vec3(0.0, 0.0, corner.gravity));
    EXPECT_LE((engine->state().ball_velocity - v).norm(), 1e-13) << engine->state().ball_velocity.transpose();
    EXPECT_EQ(engine->state().position.at(0), node);
    EXPECT_EQ(engine->state().velocity.at(0), Vec3::Zero());

    Scene edge = seed_scene(true);
    edge.ball->position = Vec3(3.0, 0.0, 7.0);
    auto drop = make_bullet_engine(edge, run);
    const NodeArrays flat = flat_positions(edge);
    const TrampolineSpec& t = edge.trampolines[0];
    double highest_after_touch = -INFINITY;
    bool touched = false;
    for (int k = 0; k < 1500; ++k) {
        drop->step();
        const State& s = drop->state();
        touched = touched || drop->contacts().nodes > 0;
        if (touched) highest_after_touch = std::max(highest_after_touch, s.ball_position.z());
        for (int iy = 0; iy < t.n; ++iy)
            for (int ix = 0; ix < t.n; ++ix)
                if (t.is_boundary(ix, iy)) {
                    ASSERT_EQ(s.position.at(ix + t.n * iy), flat.at(ix + t.n * iy)) << "step " << k;
                }
    }
    EXPECT_TRUE(touched);
    EXPECT_GT(highest_after_touch, 3.5);
}

// Trap: Bullet's own node–rigid contact must be off in engine `bullet` (collision groups nets 1/1,
// ball 2/2), or the ball would feel both laws. With contact_stiffness 0 docs/physics.md has no contact
// at all: the ball must fall through the seed net exactly as in free fall (to the round-off bound
// of FreeFallIsSemiImplicitEuler), never stopped, never kicked sideways, and Bullet must report no
// node–rigid contact in any step. The same drop in bullet_native does report Bullet contacts
// (so the count can see them) and is stopped by the net.
TEST(BulletPenalty, BulletsOwnContactIsOff) {
    Scene scene = seed_scene(true);
    scene.ball->contact_stiffness = 0;
    const RunSettings run;
    auto engine = make_bullet_engine(scene, run);
    auto native = make_bullet_native_engine(scene, run);
    const double g = scene.gravity, dt = run.dt, z0 = scene.ball->position.z();
    int native_contacts = 0;
    for (int k = 1; k <= 1500; ++k) {
        engine->step();
        native->step();
        native_contacts += introspect_bullet_engine(*native).bullet_node_contacts;
        ASSERT_EQ(introspect_bullet_engine(*engine).bullet_node_contacts, 0) << "step " << k;
        const State& s = engine->state();
        const double z = z0 - g * dt * dt * k * (k + 1) / 2.0;
        ASSERT_NEAR(s.ball_position.z(), z, k * 4 * kEps * std::max(std::abs(z), z0)) << "step " << k;
        ASSERT_EQ(s.ball_position.x(), 0.0);
        ASSERT_EQ(s.ball_position.y(), 0.0);
    }
    EXPECT_LT(engine->state().ball_position.z(), -3.0);  // through the net (free fall: −4.0 m)
    EXPECT_GT(native_contacts, 0);
    EXPECT_GT(native->state().ball_position.z(), 1.0);  // caught
}

// The penalty drop of docs/physics.md keeps a centred ball on the axis: the field's tilted normals of
// Bullet's contact (bullet_native kicks it sideways by ~6.6e-3 m/s) play no part, and the nodes'
// forces cancel by symmetry to round-off. After a full bounce (3 s) the ball must be within
// 1e-12 m of the axis (measured below 1e-14 m; the native engine drifts 0.04 m, bullet_measure
// SdfVoxelSize).
TEST(BulletPenalty, CentredDropStaysOnTheAxis) {
    const Scene scene = seed_scene(true);
    auto engine = make_bullet_engine(scene, RunSettings{});
    for (int k = 0; k < 3000; ++k) engine->step();
    EXPECT_LT(engine->state().ball_position.head<2>().norm(), 1e-12);
}

// The explicit dashpot makes the step docs/physics.md's symplectic_euler. A 3×3 net has one free node,
// the centre; under gravity it moves along z only, pulled by four links to fixed nodes at
// horizontal distance a = 1 m: with L = √(a² + z²) each link's tension is k·(L − L0) + c·dL/dt,
// dL/dt = z·vz/L, and its vertical component on the node is −T·z/L. Soft links (5 N/m, rest
// 0.5 m) let the node sag ~0.1 m, so the links tilt and the dashpot acts on the vertical motion.
// Iterating v += dt·F/m, z += dt·v here and in Bullet for 500 steps must agree to round-off
// accumulated over the steps (500 × a few eps of |z| ≈ 0.1 m: ~1e-13; bound 1e-12 m). Bullet's
// own implicit damper is backward Euler on the end-of-step velocity and parts from it by O(dt):
// measured 4.1e-4 m apart after the 500 steps; bound 1e-6 m (it shows the setting reaches Bullet).
TEST(BulletPenalty, ExplicitDashpotIsSymplecticEuler) {
    Scene scene;
    TrampolineSpec t;
    t.n = 3;
    t.stiffness = 5;
    t.rest_length = 0.5;
    scene.trampolines = {t};
    const RunSettings run;
    auto engine = make_bullet_engine(scene, run);
    BulletSettings implicit;
    implicit.link_damping = BulletLinkDamping::bullet_implicit;
    auto bullet_damped = make_bullet_engine(scene, run, implicit);
    double z = 0, vz = 0;
    for (int k = 1; k <= 500; ++k) {
        const double L = std::sqrt(t.spacing * t.spacing + z * z);
        const double tension = t.stiffness * (L - t.rest_length) + t.damping * z * vz / L;
        const double force = -t.node_mass * scene.gravity - 4 * tension * z / L;
        vz += run.dt * force / t.node_mass;
        z += run.dt * vz;
        engine->step();
        bullet_damped->step();
        ASSERT_NEAR(engine->state().position.at(4).z(), z, 1e-12) << "step " << k;
    }
    EXPECT_GT(std::abs(bullet_damped->state().position.at(4).z() - z), 1e-6);
}

// ---------------------------------------------------------------------------------------------
// Engine `bullet_native`: Bullet's own contact.

// Horizontal ball speed (m/s) when the first contact phase of a centred drop ends: the sideways
// kick the sparse signed-distance field's tilted normals give the ball (our model gives 0).
double lateral_kick_of_seed_drop(const BulletNativeSettings& settings) {
    const Scene scene = seed_scene(true);
    auto engine = make_bullet_native_engine(scene, RunSettings{}, settings);
    bool touched = false;
    for (int k = 0; k < 2000; ++k) {
        engine->step();
        const bool contact = count_contacts(scene, engine->state()).nodes > 0;
        if (touched && !contact) return engine->state().ball_velocity.head<2>().norm();
        touched = touched || contact;
    }
    return std::numeric_limits<double>::infinity();  // never left the net
}

// Trap: a coarse signed-distance grid (Bullet's 0.25 m) kicks a centred ball sideways (1.6 m/s)
// and it slides off the net. The kick is proportional to the voxel size, about 6.6 s⁻¹ × voxel
// (README): 0.0066 m/s at the default 1e-3 m. Bound 0.02 m/s = 3× that; and a 10× coarser voxel
// must kick ~10× harder (> 5×), which shows the setting reaches Bullet at all (the voxel size
// takes effect only after btSparseSdf::Reset()).
TEST(BulletNative, SignedDistanceVoxelSizeKeepsLateralKickSmall) {
    const double kick = lateral_kick_of_seed_drop(BulletNativeSettings{});
    EXPECT_LT(kick, 0.02);
    BulletNativeSettings coarse;
    coarse.sdf_voxel_size = 10 * BulletNativeSettings{}.sdf_voxel_size;
    EXPECT_GT(lateral_kick_of_seed_drop(coarse), 5 * kick);
}

// A held ball does not move, not even by round-off, yet nodes collide with it (in Bullet it is a
// static body until release). Held just below the plate, centre at z = −2.002 m so its top is at
// z = −0.002 m, it catches the centre node, which without it would swing down past its 5.1 mm
// static sag (to about −10 mm, starting from rest at the flat position). Bullet's node contact
// is a velocity constraint that brings a node exactly onto the contact surface (measured
// within 1e-8 m), so the node must stay above −0.002 m − 0.1 mm. The node then rests on the
// ball: contacts() must see it, which holds only because the sphere is made smaller by the
// collision margin (Bullet holds nodes on a skin one margin outside its sphere; a full-size
// sphere would hold them 1 mm outside the ball radius, never "in contact").
// Released at release_time = 1 s (the step starting at k = 1000), it leaves with the release
// velocity and then feels gravity.
TEST(BulletNative, HeldBallStaysUntilReleaseAndStillPushesNodes) {
    Scene scene = seed_scene(true);
    scene.ball->position = Vec3(0.0, 0.0, -2.002);
    scene.ball->velocity = Vec3(0.0, 0.0, -3.0);
    scene.ball->release_time = 1.0;
    RunSettings run;
    auto engine = make_bullet_native_engine(scene, run);
    EXPECT_FALSE(introspect_bullet_engine(*engine).ball_is_dynamic);
    const int centre = 3 + 7 * 3;  // node (3, 3) of the 7×7 net, at the plate centre
    double lowest_centre = 0;
    int steps_in_contact = 0;
    for (int k = 1; k <= 1000; ++k) {
        engine->step();
        const State& s = engine->state();
        ASSERT_EQ(s.ball_position, scene.ball->position) << "step " << k;
        ASSERT_EQ(s.ball_velocity, Vec3::Zero()) << "step " << k;
        lowest_centre = std::min(lowest_centre, s.position.at(centre).z());
        if (count_contacts(scene, s).nodes > 0) ++steps_in_contact;
    }
    EXPECT_FALSE(introspect_bullet_engine(*engine).ball_is_dynamic);
    EXPECT_GT(lowest_centre, -0.002 - 1e-4);
    EXPECT_LT(lowest_centre, -0.002 + 1e-4) << "the node never reached the ball";
    // The net reaches the ball after ~0.1 s and rests on it except for brief rebounds.
    EXPECT_GT(steps_in_contact, 500);

    engine->step();  // the step starting at t = 1 s: free, moving away from the net
    EXPECT_TRUE(introspect_bullet_engine(*engine).ball_is_dynamic);
    // Separating contact gives no impulse, so this is one free step: v = v0 − g·dt, and the
    // position moves by dt·v (semi-implicit Euler), to round-off.
    const double vz = -3.0 - scene.gravity * run.dt;
    EXPECT_NEAR(engine->state().ball_velocity.z(), vz, 1e-12);
    EXPECT_NEAR(engine->state().ball_position.z(), -2.002 + run.dt * vz, 1e-12);
}

// The same held ball in engine `bullet`: the node is held by the penalty spring instead, k_c·δ
// against the node's weight and the pull of its links (~1 N), so it sinks δ ≈ 1e-5 m at rest and
// by v·√(m/k_c) ≈ 1e-4 m while it arrives (v ≈ 0.1 m/s); 1 mm bounds both. The spring is
// elastic and the net's dashpots hardly damp vertical motion, so the node bounces on the ball
// rather than resting on it as in bullet_native: measured 180 of the 1000 steps in contact;
// at least 100. The ball itself does not move while held, whatever the nodes push.
TEST(BulletPenalty, HeldBallStaysUntilReleaseAndStillPushesNodes) {
    Scene scene = seed_scene(true);
    scene.ball->position = Vec3(0.0, 0.0, -2.002);
    scene.ball->release_time = 1.0;
    auto engine = make_bullet_engine(scene, RunSettings{});
    const int centre = 3 + 7 * 3;
    double lowest_centre = 0;
    int steps_in_contact = 0;
    for (int k = 1; k <= 1000; ++k) {
        engine->step();
        const State& s = engine->state();
        ASSERT_EQ(s.ball_position, scene.ball->position) << "step " << k;
        ASSERT_EQ(s.ball_velocity, Vec3::Zero()) << "step " << k;
        lowest_centre = std::min(lowest_centre, s.position.at(centre).z());
        if (engine->contacts().nodes > 0) ++steps_in_contact;
    }
    EXPECT_GT(lowest_centre, -0.002 - 1e-3);
    EXPECT_LT(lowest_centre, -0.002) << "the node never reached the ball";
    EXPECT_GT(steps_in_contact, 100);
    engine->step();
    EXPECT_TRUE(introspect_bullet_engine(*engine).ball_is_dynamic);
}

// bullet_native's failure on seed_offcentre (the ball from (1.5, 1.5, 7) bounces towards the
// corner; Bullet's contact ignores fixed nodes, so it ran through them near t = 8 s and gained
// 387% energy): the engine must stop with a std::runtime_error naming the time and a fixed node,
// never produce a trajectory. Measured: it stops at t = 7.339 s at node 1 of trampoline 0.
// The penalty engine runs the same 10 s through (its fixed nodes push the ball back).
TEST(BulletNative, PassThroughFixedNodesIsAnError) {
    Scene scene = seed_scene(true);
    scene.ball->position = Vec3(1.5, 1.5, 7.0);
    const RunSettings run;
    auto native = make_bullet_native_engine(scene, run);
    std::string what;
    long k = 0;
    try {
        for (; k < 10000; ++k) native->step();
    } catch (const std::runtime_error& e) {
        what = e.what();
    }
    ASSERT_FALSE(what.empty()) << "ran 10 s without stopping";
    EXPECT_NE(what.find("t = 7.3"), std::string::npos) << what;
    EXPECT_NE(what.find("fixed node "), std::string::npos) << what;
    EXPECT_NE(what.find("of trampoline 0"), std::string::npos) << what;
    auto penalty = make_bullet_engine(scene, run);
    for (int i = 0; i < 10000; ++i) penalty->step();
    EXPECT_DOUBLE_EQ(penalty->state().time, 10.0);
}

TEST(BulletNative, RejectsInvalidSettings) {
    BulletNativeSettings settings;
    settings.sdf_voxel_size = 0;
    EXPECT_THROW(make_bullet_native_engine(seed_scene(true), RunSettings{}, settings), std::invalid_argument);
    settings = {};
    settings.collision_margin = 2.5;  // not below the 2 m ball radius
    EXPECT_THROW(make_bullet_native_engine(seed_scene(true), RunSettings{}, settings), std::invalid_argument);
    settings = {};
    settings.fixed_node_depth = 1.0;
    EXPECT_THROW(make_bullet_native_engine(seed_scene(true), RunSettings{}, settings), std::invalid_argument);
}

// The traits table (core/engine_names.hpp) offers no integrator for either Bullet engine: each runs
// its own step whatever the case names, so the same case under two integrators is the same run.
TEST(BulletEngine, TraitsOfferNoIntegratorAndTheStepIgnoresTheCasesOne) {
    RunSettings euler, rk4;
    euler.integrator = "symplectic_euler";
    rk4.integrator = "rk4";
    for (const EngineId id : {EngineId::bullet, EngineId::bullet_native}) {
        const std::string name(engine_traits(id).name);
        EXPECT_TRUE(engine_traits(id).integrators.empty()) << name;
        auto make = [id](const RunSettings& run) {
            return id == EngineId::bullet ? make_bullet_engine(seed_scene(true), run)
                                          : make_bullet_native_engine(seed_scene(true), run);
        };
        auto a = make(euler), b = make(rk4);
        EXPECT_EQ(&a->traits(), &engine_traits(id));
        for (int k = 0; k < 200; ++k) {
            a->step();
            b->step();
        }
        EXPECT_TRUE(a->state().ball_position == b->state().ball_position) << name;
        EXPECT_TRUE((a->state().position.z == b->state().position.z).all()) << name;
    }
}

TEST(BulletEngine, IntrospectionRefusesOtherEngines) {
    struct NotBullet final : Engine {
        Scene s;
        State st;
        const EngineTraits& traits() const override { return engine_traits(EngineId::model); }
        void step() override {}
        const State& state() const override { return st; }
        const Scene& scene() const override { return s; }
        double dt() const override { return 1; }
        void remove_kinetic_energy() override {}
        void release_ball_now() override {}
    } other;
    EXPECT_THROW(introspect_bullet_engine(other), std::invalid_argument);
}

}  // namespace
}  // namespace tramp
