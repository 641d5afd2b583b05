// Pins the Bullet engine's mapping of spec §2 and the traps of /work/shared/spec/bullet.md that
// would make Bullet silently wrong: rest lengths reset on the first step, the ball falling
// through the net, forces merged across trampolines, layout and index mapping.
#include "reference/bullet_engine.hpp"

#include "core/observables.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace tramp {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

// The seed net of the report: n = 7, spacing 1 m, node_mass 0.1 kg, stiffness 500 N/m,
// damping 10 N·s/m, rest length 0; ball 1 kg, radius 2 m, from z = 7 m; dt = 1e-3 s.
Scene seed_scene(bool with_ball) {
    Scene scene;
    scene.trampolines.push_back(TrampolineSpec{});
    if (with_ball) scene.ball = BallSpec{};
    return scene;
}

double largest_node_speed(const State& state) {
    double speed = 0;
    for (int i = 0; i < state.velocity.size(); ++i) speed = std::max(speed, state.velocity.at(i).norm());
    return speed;
}

TEST(BulletEngine, ReportsVersionAndName) {
    EXPECT_EQ(bullet_version(), "Bullet 3.24 (float64)");
    EXPECT_EQ(make_bullet_engine(seed_scene(false), RunSettings{})->name(), "bullet");
}

// Trap: the first step calls updateConstants(), which sets every rest length to the current
// length (rest 0 would become the spacing 1 m, rest 0.5 likewise). Bullet writes m_rl nowhere
// else, so a pinned rest length must survive bit for bit: exact comparison.
TEST(BulletEngine, LinkRestLengthSurvivesStepping) {
    for (double rest_length : {0.0, 0.5}) {
        Scene scene = seed_scene(true);
        scene.trampolines[0].rest_length = rest_length;
        auto engine = make_bullet_engine(scene, RunSettings{});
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
TEST(BulletEngine, BoundaryNodesFixedInteriorNodesHaveNodeMass) {
    Scene scene = seed_scene(false);
    scene.trampolines[0].node_mass = 0.3;
    auto engine = make_bullet_engine(scene, RunSettings{});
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
TEST(BulletEngine, InitialNodesAtSpecFlatPositions) {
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
    auto engine = make_bullet_engine(scene, RunSettings{});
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
// the first one's stiffness and damping. Trampoline 1 (stiff, far away) must move exactly as it
// does alone: the nets do not interact. Not bit for bit: Bullet solves the implicit link damping
// of all nets in one conjugate-residual solve, which stops at a tolerance on the joint residual,
// so the nets are coupled at that tolerance (measured 4.5e-11 m after 200 steps). 1e-9 m is far
// below the millimetres by which a merged stiffness (5000 → 500 N/m) would move these nodes.
TEST(BulletEngine, EachTrampolineKeepsItsOwnStiffnessAndDamping) {
    TrampolineSpec soft;
    TrampolineSpec stiff;
    stiff.stiffness = 5000.0;
    stiff.damping = 1.0;
    stiff.translation = Vec3(50.0, 0.0, 0.0);
    Scene both;
    both.trampolines = {soft, stiff};
    Scene alone;
    alone.trampolines = {stiff};
    auto together = make_bullet_engine(both, RunSettings{});
    auto single = make_bullet_engine(alone, RunSettings{});
    for (int k = 0; k < 200; ++k) {
        together->step();
        single->step();
    }
    const int offset = both.node_offset(1);
    double largest_difference = 0;
    for (int i = 0; i < stiff.node_count(); ++i)
        largest_difference = std::max(
            largest_difference,
            (together->state().position.at(offset + i) - single->state().position.at(i)).norm());
    EXPECT_LT(largest_difference, 1e-9);
    // And the stiff net sags less than the soft one (a merged force would make them equal).
    const double soft_sag = -normal_displacement(both, together->state(), 0).minCoeff();
    const double stiff_sag = -normal_displacement(both, together->state(), 1).minCoeff();
    EXPECT_LT(stiff_sag, 0.5 * soft_sag);
}

// Horizontal ball speed (m/s) when the first contact phase of a centred drop ends: the sideways
// kick the sparse signed-distance field's tilted normals give the ball (our model gives 0).
double lateral_kick_of_seed_drop(const BulletSettings& settings) {
    const Scene scene = seed_scene(true);
    auto engine = make_bullet_engine(scene, RunSettings{}, settings);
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
TEST(BulletEngine, SignedDistanceVoxelSizeKeepsLateralKickSmall) {
    const double kick = lateral_kick_of_seed_drop(BulletSettings{});
    EXPECT_LT(kick, 0.02);
    BulletSettings coarse;
    coarse.sdf_voxel_size = 10 * BulletSettings{}.sdf_voxel_size;
    EXPECT_GT(lateral_kick_of_seed_drop(coarse), 5 * kick);
}

// Trap: with the default collision flags, or SDF_RD alone, the ball falls straight through.
// Dropped from z = 7 m onto the seed net, the ball (radius 2 m) must stay above z = −1.5 m: a
// ball caught by the net bottoms out near z = 1.7 m (net sag ≈ 0.27 m), one that falls through
// is in free fall and reaches z ≈ −37 m by t = 3 s, and −1.5 m is far from both. It must then
// rise above z = 2 m: Bullet's impact is inelastic, so a ball that merely stopped would stay
// below ~1.9 m; the bounce (measured apex 5.09 m) comes from energy stored in the net.
TEST(BulletEngine, DroppedBallBouncesOffSeedNet) {
    const Scene scene = seed_scene(true);
    RunSettings run;
    auto engine = make_bullet_engine(scene, run);
    double lowest = std::numeric_limits<double>::infinity();
    double highest_after_lowest = -std::numeric_limits<double>::infinity();
    bool touched = false;
    for (int k = 0; k < 3000; ++k) {
        engine->step();
        const State& s = engine->state();
        touched = touched || count_contacts(scene, s).nodes > 0;
        if (s.ball_position.z() < lowest) {
            lowest = s.ball_position.z();
            highest_after_lowest = lowest;
        }
        highest_after_lowest = std::max(highest_after_lowest, s.ball_position.z());
    }
    EXPECT_TRUE(touched) << "count_contacts never saw the ball touch a node";
    EXPECT_GT(lowest, -1.5);
    EXPECT_GT(highest_after_lowest, 2.0);
}

// Bullet integrates a free rigid body by semi-implicit Euler (gravity into the velocity first,
// then the position with the new velocity), like our symplectic_euler:
// v_k = −g·dt·k, z_k = z0 − g·dt²·k(k+1)/2. The trampoline is 100 m away, far outside the
// ball's reach. Tolerance: each step rounds z once (≤ eps·|z| ≈ 1.6e-15 m) and v once, so 3000
// steps stay below 3000·4·eps·max|z| (≈ 1.0e-11 m for |z| ≤ 37 m); the measured drift is 9e-13 m.
// Explicit Euler (z_k = z0 − g·dt²·k(k−1)/2) would differ by g·dt²·k = 0.029 m at k = 3000.
TEST(BulletEngine, FreeFallIsSemiImplicitEuler) {
    Scene scene = seed_scene(true);
    scene.trampolines[0].translation = Vec3(100.0, 0.0, 0.0);
    RunSettings run;
    auto engine = make_bullet_engine(scene, run);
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

// A held ball does not move, not even by round-off, yet nodes collide with it (in Bullet it is a
// static body until release). Held just below the plate, centre at z = −2.002 m so its top is at
// z = −0.002 m, it catches the centre node, which without it would swing down past its 5.1 mm
// static sag (to about −10 mm, starting from rest at the flat position). Bullet's node contact
// is a velocity constraint that brings a node exactly onto the contact surface (measured
// within 1e-8 m), so the node must stay above −0.002 m − 0.1 mm. The node then rests on the
// ball: count_contacts must see it, which holds only because the sphere is made smaller by the
// collision margin (Bullet holds nodes on a skin one margin outside its sphere; a full-size
// sphere would hold them 1 mm outside the ball radius, never "in contact").
// Released at release_time = 1 s (the step starting at k = 1000), it leaves with the release
// velocity and then feels gravity.
TEST(BulletEngine, HeldBallStaysUntilReleaseAndStillPushesNodes) {
    Scene scene = seed_scene(true);
    scene.ball->position = Vec3(0.0, 0.0, -2.002);
    scene.ball->velocity = Vec3(0.0, 0.0, -3.0);
    scene.ball->release_time = 1.0;
    RunSettings run;
    auto engine = make_bullet_engine(scene, run);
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

// A ball released at t = 0 (release_time 0) moves on the very first step: the release test is
// t ≥ release_time − 1e-9·dt, evaluated before the step.
TEST(BulletEngine, BallReleasedAtTimeZeroMovesOnFirstStep) {
    auto engine = make_bullet_engine(seed_scene(true), RunSettings{});
    engine->step();
    EXPECT_LT(engine->state().ball_velocity.z(), 0.0);
}

TEST(BulletEngine, ReleaseBallNowReleasesEarly) {
    Scene scene = seed_scene(true);
    scene.ball->release_time = 10.0;
    auto engine = make_bullet_engine(scene, RunSettings{});
    engine->step();
    EXPECT_EQ(engine->state().ball_position, scene.ball->position);
    engine->release_ball_now();
    engine->step();
    EXPECT_LT(engine->state().ball_position.z(), scene.ball->position.z());
}

TEST(BulletEngine, RemoveKineticEnergyZeroesEveryVelocity) {
    const Scene scene = seed_scene(true);
    auto engine = make_bullet_engine(scene, RunSettings{});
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
// bullet.md; 0.1% is far above the relaxation's residual error (speeds < 1e-9 m/s leave
// displacements converged to ~1e-9 m) and far below the 1 m-spacing sag's sensitivity to a
// wrong rest length (rest length = spacing gives a sag orders of magnitude larger).
TEST(BulletEngine, RestSagMatchesLinearSolve) {
    const Scene scene = seed_scene(false);
    auto engine = make_bullet_engine(scene, RunSettings{});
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

TEST(BulletEngine, RejectsInvalidSettings) {
    BulletSettings settings;
    settings.sdf_voxel_size = 0;
    EXPECT_THROW(make_bullet_engine(seed_scene(true), RunSettings{}, settings), std::invalid_argument);
    settings = {};
    settings.collision_margin = 2.5;  // not below the 2 m ball radius
    EXPECT_THROW(make_bullet_engine(seed_scene(true), RunSettings{}, settings), std::invalid_argument);
    Scene bad = seed_scene(false);
    bad.trampolines[0].node_mass = 0;
    EXPECT_THROW(make_bullet_engine(bad, RunSettings{}), std::invalid_argument);
}

}  // namespace
}  // namespace tramp
