// Pins the MuJoCo engine's mapping of docs/physics.md and the traps of docs/engines.md (MuJoCo) that
// would make MuJoCo silently wrong: contacts dropped when a buffer is full, rest lengths taken
// from qpos0, the 2 GB limit, the stack, fixed nodes, the contact stiffness calibration, the
// held ball, the integrator mapping. Physics against the exact equilibrium and the converged drop.
#include "mujoco/mujoco_engine.hpp"

#include "core/observables.hpp"
#include "exact/equilibrium.hpp"
#include "runs/engine_factory.hpp"
#include "runs/metrics.hpp"
#include "runs/relaxation.hpp"
#include "runs/static_problem.hpp"
#include "tests/support/test_scenes.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <limits>
#include <numbers>

namespace tramp {
namespace {

using test::seed_scene;  // n = 7, spacing 1, node_mass 0.1, k 500, c 10, rest 0; ball 1 kg, r 2, z 7, k_c 1e5

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kGravity = 9.8;

RunSettings run_with(double dt, const std::string& integrator = "symplectic_euler") {
    RunSettings run;
    run.dt = dt;
    run.integrator = integrator;
    return run;
}

// The throw of `f` as a std::invalid_argument's message ("" if it did not throw that).
template <class F>
std::string invalid_argument_of(F f) {
    try {
        f();
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return "";
}

TEST(MujocoEngine, ReportsVersionAndName) {
    EXPECT_EQ(mujoco_version(), "MuJoCo 2.2.2");
    EXPECT_EQ(make_mujoco_engine(seed_scene(false), RunSettings{})->name(), "mujoco");
    EXPECT_EQ(make_engine("mujoco", seed_scene(false), RunSettings{})->name(), "mujoco");
}

// The refusal of too large a scene rests on mujoco_sizes() computing mjData's buffer as MuJoCo
// does, before MuJoCo builds anything: it must equal what mj_makeData allocated, to the byte,
// for scenes with and without a ball, several trampolines, either solver and integrator.
// The contact buffers and the stack are what the sizes say, too.
TEST(MujocoEngine, SizesComputedFromTheSceneAreMuJoCosOwn) {
    Scene two;
    TrampolineSpec a;
    a.n = 4;
    a.spacing = 0.5;
    a.theta_x = 0.3;
    a.translation = Vec3(1.0, -2.0, 3.0);
    TrampolineSpec b;
    b.n = 5;
    b.translation = Vec3(-20.0, 5.0, 1.0);
    two.trampolines = {a, b};
    two.ball = BallSpec{};
    two.ball->radius = 0.7;
    struct Case {
        Scene scene;
        RunSettings run;
        MujocoSettings settings;
    };
    MujocoSettings cg;
    cg.solver = MujocoSolver::cg;
    const std::vector<Case> cases = {{seed_scene(false), RunSettings{}, {}},
                                     {seed_scene(true), RunSettings{}, {}},
                                     {seed_scene(true), run_with(1e-3, "rk4"), cg},
                                     {two, RunSettings{}, {}}};
    for (const Case& c : cases) {
        const MujocoSizes sizes = mujoco_sizes(c.scene, c.settings);
        auto engine = make_mujoco_engine(c.scene, c.run, c.settings);
        const MujocoIntrospection info = introspect_mujoco_engine(*engine);
        EXPECT_EQ(info.nbuffer, sizes.data_buffer_bytes) << c.scene.total_nodes() << " nodes";
        EXPECT_EQ(info.nconmax, sizes.contact_capacity);
        EXPECT_EQ(info.njmax, sizes.contact_capacity);  // a frictionless contact is one row
        EXPECT_EQ(info.nstack, sizes.nstack);
        EXPECT_EQ(info.solver, sizes.newton ? "Newton" : "CG");
    }
    // Seed ball (R = 2 m) on the seed net (a = 1 m): ⌈π·(R/a + 1)²⌉ = ⌈28.3⌉ nodes; none without a ball.
    EXPECT_EQ(mujoco_sizes(seed_scene(true)).contact_capacity, 29);
    EXPECT_EQ(mujoco_sizes(seed_scene(false)).contact_capacity, 0);
}

Scene square_net(int n) {
    Scene scene = seed_scene(true);
    scene.trampolines[0].n = n;
    return scene;
}

// Trap: mjData's buffer size is a 32-bit int in MuJoCo 2.2.2 and the tendon Jacobian is dense
// (tendons × DOFs): a 75×75 net needs 2.006 GiB, above 2^31 − 1 bytes. Such a scene is refused
// with one line before MuJoCo is called (building it would allocate gigabytes first), through
// the suite's factory too, and the largest net that fits, 74×74 (1.90 GiB), is not refused.
TEST(MujocoEngine, SceneAboveTheTwoGigabyteLimitIsRefusedBeforeBuilding) {
    const Scene too_large = square_net(75);
    const std::string why = mujoco_refusal(too_large);
    ASSERT_FALSE(why.empty());
    EXPECT_EQ(why.find('\n'), std::string::npos) << why;
    EXPECT_NE(why.find("2 GB"), std::string::npos) << why;
    EXPECT_GT(mujoco_sizes(too_large).data_buffer_bytes, INT_MAX);
    EXPECT_EQ(invalid_argument_of([&] { make_mujoco_engine(too_large, RunSettings{}); }), why);
    EXPECT_EQ(invalid_argument_of([&] { make_engine("mujoco", too_large, RunSettings{}); }), why);

    const Scene largest = square_net(74);
    EXPECT_EQ(mujoco_refusal(largest), "");
    EXPECT_LE(mujoco_sizes(largest).data_buffer_bytes, INT_MAX);
}

// symplectic_euler → MuJoCo's Euler, rk4 → RK4; every other integrator of the suite (and any
// name) is refused with a message naming the integrator and the engine.
TEST(MujocoEngine, IntegratorsMapOntoEulerAndRk4AndOthersAreRefused) {
    EXPECT_EQ(introspect_mujoco_engine(*make_mujoco_engine(seed_scene(true), run_with(1e-3))).integrator, "Euler");
    EXPECT_EQ(introspect_mujoco_engine(*make_mujoco_engine(seed_scene(true), run_with(1e-3, "rk4"))).integrator, "RK4");
    for (const std::string integrator : {"velocity_verlet", "implicit_euler", "contact_substep", "leapfrog"}) {
        const std::string why =
            invalid_argument_of([&] { make_mujoco_engine(seed_scene(true), run_with(1e-3, integrator)); });
        EXPECT_NE(why.find("'" + integrator + "'"), std::string::npos) << why;
        EXPECT_NE(why.find("mujoco"), std::string::npos) << why;
    }
}

// The traits table (core/engine_names.hpp) offers exactly the integrators the engine maps, so a
// job plan taken before MuJoCo is built agrees with what building it would refuse.
TEST(MujocoEngine, TraitsOfferExactlyTheIntegratorsItMaps) {
    const EngineTraits& traits = engine_traits(EngineId::mujoco);
    EXPECT_EQ(&make_mujoco_engine(seed_scene(false), RunSettings{})->traits(), &traits);
    for (const std::string& integrator : integrator_names())
        EXPECT_EQ(mujoco_integrator_refusal(integrator).empty(), traits.integrator(integrator) != nullptr)
            << integrator;
}

// Trap: a full contact buffer only sets a warning counter, and MuJoCo drops the contacts beyond
// it. With room for 3 contacts, the seed ball dropped over the centre of the cell at (0.5, 0.5)
// (it lands on the cell's four corner nodes at once) must throw at the first step that starts
// with more than 3 nodes inside the ball (MuJoCo finds contacts at the start of a step), and
// not before.
TEST(MujocoEngine, ContactBufferOverflowThrowsInsteadOfDroppingContacts) {
    Scene scene = seed_scene(true);
    scene.ball->position = Vec3(0.5, 0.5, 7);
    MujocoSettings settings;
    settings.contact_capacity = 3;
    auto engine = make_mujoco_engine(scene, run_with(1e-3), settings);
    int thrown_at = -1;
    int contacts_before = 0;
    for (int k = 0; k < 1500 && thrown_at < 0; ++k) {
        contacts_before = count_contacts(scene, engine->state()).nodes;
        try {
            engine->step();
        } catch (const std::runtime_error& e) {
            thrown_at = k;
            EXPECT_NE(std::string(e.what()).find("contact buffer full"), std::string::npos) << e.what();
            break;
        }
        ASSERT_LE(contacts_before, 3) << "step " << k << " ran with more contacts than the buffer holds";
    }
    ASSERT_GE(thrown_at, 0) << "no overflow detected";
    EXPECT_GT(contacts_before, 3);
}

// Trap: springlength defaults to −1, "the tendon's length at qpos0", which would make every
// rest length the spacing. Each tendon must hold its trampoline's rest length, stiffness and
// damping bit for bit (written with round-trip precision), for rest 0, below and above the
// spacing, per trampoline.
TEST(MujocoEngine, TendonsHoldTheRestLengthStiffnessAndDamping) {
    for (double rest_length : {0.0, 0.5, 1.5}) {
        Scene scene = seed_scene(true);
        scene.trampolines[0].rest_length = rest_length;
        TrampolineSpec other;
        other.n = 4;
        other.stiffness = 1234.5;
        other.damping = 0.3;
        other.rest_length = 0.1;
        other.translation = Vec3(30, 0, 0);
        scene.trampolines.push_back(other);
        auto engine = make_mujoco_engine(scene, run_with(1e-3));
        for (int k = 0; k < 10; ++k) engine->step();
        const MujocoIntrospection info = introspect_mujoco_engine(*engine);
        const int first = scene.trampolines[0].link_count();  // 84
        ASSERT_EQ(static_cast<int>(info.tendon_spring_length.size()), first + other.link_count());
        for (int i = 0; i < static_cast<int>(info.tendon_spring_length.size()); ++i) {
            const TrampolineSpec& t = scene.trampolines[i < first ? 0 : 1];
            ASSERT_EQ(info.tendon_spring_length[i], t.rest_length) << "tendon " << i;
            ASSERT_EQ(info.tendon_stiffness[i], t.stiffness) << "tendon " << i;
            ASSERT_EQ(info.tendon_damping[i], t.damping) << "tendon " << i;
        }
    }
}

// Boundary nodes are bodies without joints: through a whole impact they stay at their flat
// positions at rest, bit for bit, while every interior node moves.
TEST(MujocoEngine, FixedNodesNeverMove) {
    const Scene scene = seed_scene(true);
    auto engine = make_mujoco_engine(scene, run_with(1e-3));
    for (int k = 0; k < 1300; ++k) engine->step();  // contact from t ≈ 1.01 s on
    const TrampolineSpec& t = scene.trampolines[0];
    const MujocoIntrospection info = introspect_mujoco_engine(*engine);
    for (int iy = 0; iy < t.n; ++iy)
        for (int ix = 0; ix < t.n; ++ix) {
            const int i = ix + t.n * iy;
            const Vec3 moved = engine->state().position.at(i) - t.flat_position(ix, iy);
            if (t.is_boundary(ix, iy)) {
                EXPECT_EQ(info.node_joint_count[i], 0);
                EXPECT_EQ(moved.norm(), 0.0) << "fixed node (" << ix << ", " << iy << ")";
                EXPECT_EQ(engine->state().velocity.at(i).norm(), 0.0);
            } else {
                EXPECT_EQ(info.node_joint_count[i], 3);
                EXPECT_GT(moved.norm(), 1e-3) << "free node (" << ix << ", " << iy << ")";
            }
        }
}

// A fixed node pushes the ball as a free one does (its geom is on a static body, which MuJoCo
// still pairs with the ball). A 0.5 m ball dropped 1 m onto the corner node (−3, −3, 0), alone
// within its radius (the neighbours are 1 m away): elastic penalty, so it comes back up. Caught
// by the spring it bottoms out at about r − √(2·m·g·h/k_c) = 0.5 − 0.014 m; one that fell through
// would be in free fall (z ≈ −3 m by the end). The normal is exactly vertical, so x and y never
// change. It must rise again above 1.3 m (from 1.5 m; symplectic Euler at dt = 1e-3 s changes
// the energy of a 316 rad/s contact oscillation by a few percent at most).
TEST(MujocoEngine, FixedNodePushesTheBallBack) {
    Scene scene = seed_scene(true);
    scene.ball->radius = 0.5;
    scene.ball->position = Vec3(-3, -3, 1.5);
    auto engine = make_mujoco_engine(scene, run_with(1e-3));
    double lowest = std::numeric_limits<double>::infinity();
    double highest_after_lowest = -lowest;
    for (int k = 0; k < 1200; ++k) {
        engine->step();
        const State& s = engine->state();
        if (s.ball_position.z() < lowest) {
            lowest = s.ball_position.z();
            highest_after_lowest = lowest;
        }
        highest_after_lowest = std::max(highest_after_lowest, s.ball_position.z());
        ASSERT_EQ(s.ball_position.x(), -3.0);
        ASSERT_EQ(s.ball_position.y(), -3.0);
    }
    EXPECT_GT(lowest, 0.47);
    EXPECT_LT(lowest, 0.5);
    EXPECT_GT(highest_after_lowest, 1.3);
}

// The held ball stays at its start, at rest, through every step that starts before release_time
// (rule: free for the step starting at t once t ≥ release_time − 1e-9·dt), then leaves with the
// case's velocity: the first free step is one symplectic Euler step of free fall, v = v0 − g·dt·ẑ,
// X = X0 + dt·v, to round-off (a few ulps of 7 m: 1e-14 m). release_time 0.05 = 50 steps of
// 1e-3 s in decimal but not in binary: the slack must count it as reached at step 50;
// 0.0505 releases at step 51.
TEST(MujocoEngine, HeldBallStaysUntilReleaseThenMovesWithItsVelocity) {
    for (const auto& [release_time, first_free_step] : {std::pair{0.05, 50}, std::pair{0.0505, 51}}) {
        Scene scene = seed_scene(true);
        scene.ball->release_time = release_time;
        scene.ball->velocity = Vec3(0.3, -0.2, 1.5);
        const Vec3 start = scene.ball->position;
        auto engine = make_mujoco_engine(scene, run_with(1e-3));
        for (int k = 0; k < first_free_step; ++k) {
            engine->step();
            ASSERT_EQ(engine->state().ball_position, start) << "release " << release_time << ", step " << k;
            ASSERT_EQ(engine->state().ball_velocity, Vec3::Zero());
        }
        engine->step();
        const Vec3 v = scene.ball->velocity - Vec3(0, 0, kGravity * 1e-3);
        EXPECT_NEAR((engine->state().ball_velocity - v).norm(), 0.0, 1e-14) << "release " << release_time;
        EXPECT_NEAR((engine->state().ball_position - (start + 1e-3 * v)).norm(), 0.0, 1e-14);
    }
}

// Free fall with no net in reach (ball 100 m to the side): MuJoCo's Euler is symplectic Euler,
// z_k = z0 + v0·k·dt − g·dt²·k(k+1)/2, and RK4 integrates constant acceleration exactly,
// z = z0 + v0·t − g·t²/2. After 3000 steps of 1e-3 s both hold to 1e-9 m: round-off in the
// sums is ~k·eps·|z| ≈ 3e-11 m, while the other scheme is off by g·dt·t/2 = 0.015 m, and
// explicit Euler (position with the old velocity) would be off by the same.
TEST(MujocoEngine, FreeFallFollowsTheSchemesClosedForms) {
    Scene scene = seed_scene(true);
    scene.ball->position = Vec3(100, 0, 7);
    scene.ball->velocity = Vec3(0, 0, 2);
    const double dt = 1e-3, z0 = 7, v0 = 2;
    const int steps = 3000;
    for (const std::string integrator : {"symplectic_euler", "rk4"}) {
        auto engine = make_mujoco_engine(scene, run_with(dt, integrator));
        for (int k = 1; k <= steps; ++k) {
            engine->step();
            const double t = k * dt;
            const double expected = integrator == "rk4" ? z0 + v0 * t - kGravity * t * t / 2
                                                        : z0 + v0 * t - kGravity * dt * dt * k * (k + 1) / 2.0;
            ASSERT_NEAR(engine->state().ball_position.z(), expected, 1e-9) << integrator << " step " << k;
            ASSERT_NEAR(engine->state().ball_velocity.z(), v0 - kGravity * t, 1e-9) << integrator << " step " << k;
        }
        EXPECT_EQ(engine->state().ball_position.x(), 100.0);
    }
}

// The direct solref of every node geom, set after loading: −K_c·(1 − d)·Â with d = 1e-4 and
// Â = 1/m_ball + 1/m_node (a free node) or 1/m_ball (a fixed one), MuJoCo's body_invweight0
// being 1/m for a body on three slide joints. Off-seed masses and k_c so no coincidence passes;
// 1e-12 relative allows the round-off of MuJoCo's invweight0 (a mean of three diagonal entries
// of J·M⁻¹·Jᵀ).
TEST(MujocoEngine, ContactStiffnessIsCalibratedFromInvweight0) {
    Scene scene = seed_scene(true);
    scene.trampolines[0].node_mass = 0.3;
    scene.ball->mass = 0.7;
    scene.ball->contact_stiffness = 7e4;
    auto engine = make_mujoco_engine(scene, run_with(1e-3));
    const MujocoIntrospection info = introspect_mujoco_engine(*engine);
    const TrampolineSpec& t = scene.trampolines[0];
    for (int iy = 0; iy < t.n; ++iy)
        for (int ix = 0; ix < t.n; ++ix) {
            const double a_hat = 1 / 0.7 + (t.is_boundary(ix, iy) ? 0.0 : 1 / 0.3);
            const double expected = -7e4 * (1 - 1e-4) * a_hat;
            EXPECT_NEAR(info.node_contact_solref[ix + t.n * iy], expected, 1e-12 * std::abs(expected));
        }
}

// Relaxes `problem` in MuJoCo (symplectic Euler) and returns the resting state.
State relaxed_state(const Scene& problem, double dt = 1e-3) {
    auto engine = make_mujoco_engine(problem, run_with(dt));
    const RelaxationResult r = relax(*engine, 200'000);
    EXPECT_TRUE(r.converged) << "after " << r.steps << " steps, speed " << r.max_speed;
    return engine->state();
}

// The calibration at rest, against the exact penalty answer, for a ball resting on one node
// exactly above it (the contact normal is exactly vertical, so the frictionless ball, unstable
// on a node, cannot start to roll): (a) a fixed node, the corner of the seed net under a 0.5 m,
// 1 kg ball alone within reach: the ball rests at z = r − m·g/k_c; (b) the free centre node of
// a 3×3 net (rest 0, so the links pull it by −4k·X) under the seed ball: the node rests at
// z_n = −(m_n + m_b)·g/(4k), the ball at z_n + r − m_b·g/k_c. Relaxation stops when every speed
// is below 1e-9 m/s one step after a reset, leaving at most m·1e-9/dt unbalanced: 1e-6 N on the
// ball, 1e-7 N on the node: in (a) 1e-11 m on the 1e5 N/m contact spring, in (b) at most
// 1e-6/2000 + 1e-6/1e5 ≈ 5e-10 m (the contact in series with the node's 2000 N/m). Bound
// 1e-9 m: 1e-5 of the 9.8e-5 m penetration, which an uncalibrated stiffness would miss by its
// factor (1 + m_b/m_n = 11 for the free node). (b) relaxes at dt = 2e-4 s: at 1e-3 s the
// contact mode of ball and node (ω = √(k_c·(1/m_b + 1/m_n)) = 1049 rad/s, ω·dt ≈ 1) keeps the
// node chattering on and off the ball, a cycle of ~0.1 m/s that kinetic damping never ends.
TEST(MujocoEngine, BallRestingOnOneNodeMatchesThePenaltyLaw) {
    {
        Scene scene = seed_scene(true);
        scene.ball->radius = 0.5;
        scene.ball->position = Vec3(-3, -3, 0.5 - 5e-5);
        const State rest = relaxed_state(scene);
        EXPECT_NEAR(rest.ball_position.z(), 0.5 - 1.0 * kGravity / 1e5, 1e-9);
    }
    {
        Scene scene = seed_scene(true);
        scene.trampolines[0].n = 3;
        scene.ball->position = Vec3(0, 0, 2 - 1e-3);
        const State rest = relaxed_state(scene, 2e-4);
        const double node_z = -(0.1 + 1.0) * kGravity / (4 * 500.0);
        EXPECT_NEAR(rest.position.z[4], node_z, 1e-9);
        EXPECT_NEAR(rest.ball_position.z(), node_z + 2.0 - 1.0 * kGravity / 1e5, 1e-9);
        EXPECT_EQ(rest.ball_position.x(), 0.0);  // it did not roll
    }
}

// rest_sag by relaxation against the exact Newton solve, within 1e-6 relative (the brief's
// target): the seed net (linear, rest 0), a nonlinear one (rest 0.5) and a rotated, translated
// 5×5 net of spacing 0.8 (the mapping of Rx(θ) and the centring). Relaxation leaves at most
// 1e-7 N on a 0.1 kg node (m·1e-9/dt), i.e. ~1e-10 m over the net's ≳ 500 N/m: 2e-8 of the
// 5 mm sag (measured 2.0e-8 and 1.1e-8 for the seed nets).
TEST(MujocoEngine, RestSagMatchesNewton) {
    Scene tilted = seed_scene(false);
    tilted.trampolines[0].n = 5;
    tilted.trampolines[0].spacing = 0.8;
    tilted.trampolines[0].theta_x = 0.4;
    tilted.trampolines[0].translation = Vec3(1, 2, 3);
    Scene slack = seed_scene(false);
    slack.trampolines[0].rest_length = 0.5;
    for (const Scene& scene : {seed_scene(false), slack, tilted}) {
        const Scene problem = rest_problem(scene);
        const EquilibriumResult exact = solve_equilibrium(problem);
        ASSERT_TRUE(exact.converged) << exact.failure;
        const double expected = measure_static(problem, exact.state).sag;
        EXPECT_NEAR(measure_static(problem, relaxed_state(problem)).sag, expected, 1e-6 * std::abs(expected))
            << "rest_length " << scene.trampolines[0].rest_length << ", theta_x " << scene.trampolines[0].theta_x;
    }
}

// loaded_sag and ball_rest_z of the seed case (the ball resting in the cell at (0.5, 0.5)), by
// relaxation against Newton, within 1e-6 relative. Same residual bound as above; measured
// 4.6e-9 (sag) and 8e-11 (ball height).
TEST(MujocoEngine, LoadedSagAndBallRestZMatchNewton) {
    const Scene problem = *loaded_problem(seed_scene(true));
    const EquilibriumResult exact = solve_equilibrium(problem);
    ASSERT_TRUE(exact.converged) << exact.failure;
    const StaticMeasures expected = measure_static(problem, exact.state);
    const StaticMeasures got = measure_static(problem, relaxed_state(problem));
    EXPECT_NEAR(got.sag, expected.sag, 1e-6 * std::abs(expected.sag));
    EXPECT_NEAR(got.ball_height, expected.ball_height, 1e-6 * std::abs(expected.ball_height));
}

// The seed drop with RK4 at dt = 5e-5 s against the converged apex_1 = 5.08743 m of an
// independent implementation, within 0.05% (the target for this engine); measured +3.6e-5 relative
// (mujoco_measure: +5.6e-4 at 1e-4, so 1e-4 would not do; +7e-6 at 1e-5). contact_duration_1
// (docs/metrics.md's phases, chatter merged) against 0.10262 s, its value at dt 2.5e-5 and 1e-5: the
// phase ends are quantised to dt, so ±2·dt = 1e-4 s, plus the measured 3e-5 s drift from dt
// 5e-5 to 1e-5: 2e-4 s. The run stops past the apex (the flight's z falls again).
// Also: the automatic contact buffer and stack were large enough (the run would have thrown).
TEST(MujocoEngine, SeedDropRk4ApexAndContactDuration) {
    const Scene scene = seed_scene(true);
    const double dt = 5e-5;
    auto engine = make_mujoco_engine(scene, run_with(dt, "rk4"));
    Trajectory trajectory;
    auto sample = [&] {
        const State& s = engine->state();
        const ContactCount c = engine->contacts();
        trajectory.push_back({s.time, s.ball_position, s.ball_velocity, c.nodes, c.first_trampoline, 0.0, false});
    };
    sample();
    bool left_the_net = false;
    while (engine->state().time < 3.0) {
        engine->step();
        sample();
        const Sample& now = trajectory.back();
        left_the_net = left_the_net || (now.contacts == 0 && now.velocity.z() > 0 && now.time > 1.2);
        if (left_the_net && now.velocity.z() < -0.1) break;  // 0.01 s past the apex
    }
    const Metrics metrics = dynamic_metrics(trajectory);
    const auto apex = find_metric(metrics, "apex_1");
    const auto duration = find_metric(metrics, "contact_duration_1");
    ASSERT_TRUE(apex && duration);
    EXPECT_NEAR(*apex, 5.08743, 5e-4 * 5.08743);
    EXPECT_NEAR(*duration, 0.10262, 2e-4);
    const MujocoIntrospection info = introspect_mujoco_engine(*engine);
    EXPECT_GE(info.maxuse_con, 1);
    EXPECT_LE(info.maxuse_con, info.nconmax);
    EXPECT_LT(info.maxuse_stack, info.nstack);
}

// The automatic contact buffer on a dense net that wraps the ball: a 20 kg ball of radius 1 m
// set down on a soft 15×15 net (spacing 0.25 m, stiffness 50 N/m) sinks in and touches ~20
// nodes at once (measured 21). Capacity ⌈π·(1/0.25 + 1)²⌉ = 79 by the sizing rule; the 1.5 s
// run must not throw and must really have used more than 15 contacts at once.
TEST(MujocoEngine, AutomaticContactBufferHoldsADenseNet) {
    Scene scene = seed_scene(true);
    scene.trampolines[0].n = 15;
    scene.trampolines[0].spacing = 0.25;
    scene.trampolines[0].stiffness = 50;
    scene.ball->radius = 1.0;
    scene.ball->mass = 20;
    scene.ball->position = Vec3(0.1, 0.05, 1.0);
    auto engine = make_mujoco_engine(scene, run_with(1e-3));
    for (int k = 0; k < 1500; ++k) engine->step();
    const MujocoIntrospection info = introspect_mujoco_engine(*engine);
    EXPECT_EQ(info.nconmax, 79);
    EXPECT_GT(info.maxuse_con, 15);
    EXPECT_LT(info.maxuse_stack, info.nstack);
}

// Trap: MuJoCo's default error handler prints, waits for Enter and exits the process. A stack
// too small for a step in contact (but enough for the steps before) must end in an exception at
// the first contact. The stack size is set midway between what the free fall and the contact
// steps use, measured on an engine with the automatic stack.
TEST(MujocoEngine, MuJoCoErrorThrowsInsteadOfExiting) {
    const Scene scene = seed_scene(true);
    long long free_fall_stack = 0, contact_stack = 0;
    {
        auto engine = make_mujoco_engine(scene, run_with(1e-3));
        for (int k = 0; k < 900; ++k) engine->step();  // t = 0.9 s, contact begins near 1.01 s
        free_fall_stack = introspect_mujoco_engine(*engine).maxuse_stack;
        for (int k = 0; k < 300; ++k) engine->step();
        contact_stack = introspect_mujoco_engine(*engine).maxuse_stack;
    }
    ASSERT_GT(contact_stack, free_fall_stack + 10);
    MujocoSettings settings;
    settings.nstack = (free_fall_stack + contact_stack) / 2;
    auto engine = make_mujoco_engine(scene, run_with(1e-3), settings);
    for (int k = 0; k < 900; ++k) engine->step();
    try {
        for (int k = 0; k < 300; ++k) engine->step();
        FAIL() << "no error with a stack of " << settings.nstack;
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("Stack overflow"), std::string::npos) << e.what();
    }
}

// Layout and index mapping for several trampolines: node ix + n·iy of trampoline t sits at
// TrampolineSpec::flat_position for a rotated, translated plate of spacing 0.5 (positions are
// written with round-trip precision and come back as flat + 0: exact), trampoline 1 starts at
// Scene::node_offset(1), and a net moves exactly as it does alone (no coupling between nets:
// 1e-12 m allows for a different summation order in MuJoCo's sparse products).
TEST(MujocoEngine, TrampolinesKeepTheirLayoutAndMoveIndependently) {
    Scene scene;
    TrampolineSpec a;
    a.n = 4;
    a.spacing = 0.5;
    a.theta_x = 0.3;
    a.translation = Vec3(1.0, -2.0, 3.0);
    TrampolineSpec b = a;
    b.n = 5;
    b.theta_x = -0.7;
    b.stiffness = 5000;
    b.damping = 1;
    b.translation = Vec3(-20.0, 5.0, 1.0);
    scene.trampolines = {a, b};
    auto together = make_mujoco_engine(scene, run_with(1e-3));
    const State& s = together->state();
    ASSERT_EQ(s.position.size(), scene.total_nodes());
    for (int t = 0; t < 2; ++t) {
        const TrampolineSpec& spec = scene.trampolines[t];
        for (int iy = 0; iy < spec.n; ++iy)
            for (int ix = 0; ix < spec.n; ++ix)
                ASSERT_EQ(s.position.at(scene.node_offset(t) + ix + spec.n * iy), spec.flat_position(ix, iy));
    }
    Scene alone;
    alone.trampolines = {b};
    auto single = make_mujoco_engine(alone, run_with(1e-3));
    for (int k = 0; k < 200; ++k) {
        together->step();
        single->step();
    }
    double difference = 0;
    for (int i = 0; i < b.node_count(); ++i)
        difference =
            std::max(difference,
                     (together->state().position.at(scene.node_offset(1) + i) - single->state().position.at(i)).norm());
    EXPECT_LT(difference, 1e-12);
    EXPECT_GT(-normal_displacement(scene, together->state(), 1).minCoeff(), 1e-4);  // it did sag
}

// remove_kinetic_energy() zeroes every velocity, nodes and ball; the next step starts from rest.
TEST(MujocoEngine, RemoveKineticEnergyStopsEverything) {
    auto engine = make_mujoco_engine(seed_scene(true), run_with(1e-3));
    for (int k = 0; k < 1100; ++k) engine->step();
    engine->remove_kinetic_energy();
    const State& s = engine->state();
    EXPECT_EQ(s.ball_velocity, Vec3::Zero());
    EXPECT_EQ((s.velocity.x.abs() + s.velocity.y.abs() + s.velocity.z.abs()).maxCoeff(), 0.0);
}

}  // namespace
}  // namespace tramp
