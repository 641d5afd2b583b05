// Engine `bullet`: the scene of spec §2 built in Bullet 3.24's deformable world (float64) and
// stepped by it. No Bullet header is included here, so nothing outside reference/ sees Bullet.
// reference/README.md maps every case column onto Bullet and lists what cannot map.
#pragma once

#include "core/engine.hpp"
#include "core/scene.hpp"

#include <memory>
#include <string>
#include <vector>

namespace tramp {

// Bullet-only knobs that have no column in the case tables. Defaults measured with
// `build/release/tests/reference/bullet_measure`.
struct BulletSettings {
    // Soft-body collision margin (m). Bullet holds a node on a skin one margin outside its
    // sphere; the engine makes the sphere one margin smaller than ball_radius, so contact sits
    // at |X − C| = ball_radius as in spec §2 and the margin itself drops out: the seed drop's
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
};

// Builds the scene in a btDeformableMultiBodyDynamicsWorld. RunSettings::integrator is ignored:
// Bullet has one scheme (explicit elastic and gravity forces, implicit link damping, then
// positions from the new velocities), closest to our symplectic_euler.
// Throws std::invalid_argument for a scene validate_scene() rejects, dt ≤ 0, a collision margin
// ≤ 0 or not below ball_radius, or a voxel size ≤ 0.
std::unique_ptr<Engine> make_bullet_engine(const Scene& scene, const RunSettings& run,
                                           const BulletSettings& settings = {});

// "Bullet 3.24 (float64)": btGetVersion() of the headers compiled in (Bullet has no run-time
// version query) and the width of btScalar.
std::string bullet_version();

// What Bullet holds, for tests that pin Bullet's silent traps (rest lengths reset on the first
// step, fixed nodes). Arrays are concatenated over trampolines in scene order; links of one
// trampoline in Bullet's link order, nodes in State's layout.
struct BulletIntrospection {
    std::vector<double> link_rest_length;    // m
    std::vector<double> node_inverse_mass;   // 1/kg, 0 for fixed nodes
    bool ball_is_dynamic = false;            // false while held (a static body) or absent
};

// Throws std::invalid_argument if `engine` is not made by make_bullet_engine.
BulletIntrospection introspect_bullet_engine(const Engine& engine);

}  // namespace tramp
