// Two engines built on Bullet 3.24's deformable world (float64), the same soft bodies and rigid
// sphere, two contact laws:
//   `bullet`         docs/physics.md's penalty ball, applied through Bullet's force API (the reference
//                    that judges the model: the same physics, other code);
//   `bullet_native`  Bullet's own node–rigid constraint contact, as a Bullet user gets it (a
//                    labelled contact-law study, never a judge of bounce heights).
// No Bullet header is included here, so nothing outside reference/ sees Bullet.
// reference/README.md maps every case column onto Bullet and lists what cannot map.
#pragma once

#include "core/engine.hpp"
#include "core/scene.hpp"

#include <memory>
#include <string>
#include <vector>

namespace tramp {

// Where the link dashpot of engine `bullet` is integrated (reference/README.md, "Link damping").
enum class BulletLinkDamping {
    // An explicit dashpot in our own Bullet force, from the velocities at the start of the step;
    // btDeformableMassSpringForce keeps only the spring (damping 0). The step is then docs/physics.md's
    // symplectic_euler. The default.
    explicit_dashpot,
    // btDeformableMassSpringForce's own damper, which Bullet solves implicitly (backward Euler on
    // the end-of-step velocity): O(dt) off symplectic_euler, the same limit as dt → 0.
    bullet_implicit,
};

// Knobs of engine `bullet` that have no column in the case tables.
struct BulletSettings {
    BulletLinkDamping link_damping = BulletLinkDamping::explicit_dashpot;
};

// Knobs of engine `bullet_native` that have no column in the case tables. Defaults measured with
// `build/release/tests/reference/bullet_measure`.
struct BulletNativeSettings {
    // Soft-body collision margin (m). Bullet holds a node on a skin one margin outside its
    // sphere; the engine makes the sphere one margin smaller than ball_radius, so contact sits
    // at |X − C| = ball_radius as in docs/physics.md and the margin itself drops out: the seed drop's
    // apex and lowest point agree to 5 digits for every margin from 3e-3 m down to 1e-5 m
    // (0.01 m already shifts the apex by 0.75%). 1e-3 m keeps a factor 3 from that edge.
    // Bullet's own default 0.25 m would make a radius-2 ball act as radius 2.25 m.
    double collision_margin = 1e-3;
    // Voxel size (m) of Bullet's sparse signed-distance grid around the sphere. Its normal is
    // one finite difference per voxel, tilted by up to voxel/(2·radius), so even a centred ball
    // is kicked sideways, by 6.6 s⁻¹ × voxel in the seed drop (measured: 1.6 m/s at 0.25 m,
    // 0.066 at 0.01, 0.0066 at 1e-3, 0.0033 at 5e-4; apex_1 is converged to 5 digits from
    // 2e-3 m down). Cost: the seed drop takes 0.053 s CPU at 0.01 m, 0.068 s at 1e-3 m; a
    // dense net (41×41 at 0.1 m) under the ball 1.9 s per simulated s at 2e-3 m, 3.3 s at 1e-3 m.
    // 1e-3 m: a kick below 0.1% of the 7.6 m/s rebound speed for ~25% more time on seed-sized
    // nets; raise it for dense nets where cost matters more than a mm/s sideways.
    double sdf_voxel_size = 1e-3;
    // Bullet's node contact never acts on a fixed node (inverse mass 0), so nothing stops the
    // ball at the boundary: on seed_offcentre it ran through the fixed corner nodes near
    // t = 8 s and gained 387% energy. The engine refuses to go on (std::runtime_error naming the
    // time and the node) once the ball's centre is closer than ball_radius·(1 − fixed_node_depth)
    // to a fixed node. Measured (reference/README.md, "Fixed nodes"): where bullet_native is
    // sound the nearest fixed node stays 1.73 radii from the centre (seed_drop); where it fails,
    // fixed nodes get 13% (seed_four), 30% (hard_boundary) and 58% (seed_offcentre) of the
    // radius deep. 1% is 20 collision margins (a node Bullet holds sits one margin out) and
    // trips at the start of each pass-through (seed_offcentre: t = 7.339 s), before its energy
    // gain shows.
    double fixed_node_depth = 0.01;
};

// Engine `bullet`: docs/physics.md's scene in a btDeformableMultiBodyDynamicsWorld, the penalty ball in
// our own Bullet force (nodes) and a velocity kick (ball), Bullet's own node–rigid contact off.
// RunSettings::integrator is ignored: the step is symplectic_euler (explicit_dashpot) or
// symplectic_euler with backward-Euler link damping (bullet_implicit).
// Throws std::invalid_argument for a scene validate_scene() rejects or dt ≤ 0.
std::unique_ptr<Engine> make_bullet_engine(const Scene& scene, const RunSettings& run,
                                           const BulletSettings& settings = {});

// Engine `bullet_native`: the same world with Bullet's node–rigid contact (a velocity-level
// constraint, inelastic impact, no contact_stiffness). RunSettings::integrator is ignored.
// Throws std::invalid_argument for a scene validate_scene() rejects, dt ≤ 0, a collision margin
// ≤ 0 or not below ball_radius, a voxel size ≤ 0 or a fixed_node_depth outside (0, 1).
// step() throws std::runtime_error naming the time and the node when the ball passes through a
// fixed node (see BulletNativeSettings::fixed_node_depth).
std::unique_ptr<Engine> make_bullet_native_engine(const Scene& scene, const RunSettings& run,
                                                  const BulletNativeSettings& settings = {});

// "Bullet 3.24 (float64)": btGetVersion() of the headers compiled in (Bullet has no run-time
// version query) and the width of btScalar.
std::string bullet_version();

// What Bullet holds, for tests that pin Bullet's silent traps (rest lengths reset on the first
// step, forces merged by type, applied force counted twice, contact that must be off). Arrays are
// concatenated over trampolines in scene order; links of one trampoline in Bullet's link order,
// nodes in State's layout.
struct BulletIntrospection {
    std::vector<double> link_rest_length;  // m
    std::vector<double> node_inverse_mass;  // 1/kg, 0 for fixed nodes
    bool ball_is_dynamic = false;  // false while held (a static body) or absent
    // The deformable solver's force list: Bullet's btDeformableLagrangianForceType of each.
    std::vector<int> force_types;
    // Bullet's own node–rigid contacts found in the last step, over every net (`bullet`: always 0).
    int bullet_node_contacts = 0;
    // `bullet` only: how often Bullet has called the penalty force's explicit-force method (once
    // per step when registered once), and the nodes it pushed in the last step.
    long penalty_force_calls = 0;
    int penalty_nodes = 0;
};

// Throws std::invalid_argument if `engine` is made by neither make_bullet_engine nor
// make_bullet_native_engine.
BulletIntrospection introspect_bullet_engine(const Engine& engine);

}  // namespace tramp
