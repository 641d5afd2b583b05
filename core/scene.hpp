// Scene description shared by every engine (docs/physics.md). Plain data: no CSV, no Bullet, no CLI.
// Units are SI: m, kg, s, N/m, N·s/m, rad.
#pragma once

#include <Eigen/Core>

#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace tramp {

using Vec3 = Eigen::Vector3d;

// One square n×n spring–dashpot net, fixed on its boundary, rotated about x and translated.
struct TrampolineSpec {
    int n = 7;  // nodes per side (≥ 3)
    double spacing = 1.0;  // distance between neighbouring nodes at t = 0 (m)
    double node_mass = 0.1;  // kg
    double stiffness = 500.0;  // link stiffness (N/m)
    double damping = 10.0;  // link dashpot along the link (N·s/m)
    double rest_length = 0.0;  // link rest length (m)
    double theta_x = 0.0;  // right-hand rotation about x (rad)
    Vec3 translation = Vec3::Zero();  // world position of the plate centre (m)

    int node_count() const { return n * n; }
    int link_count() const { return 2 * n * (n - 1); }
    double half_width() const { return spacing * (n - 1) / 2.0; }
    bool is_boundary(int ix, int iy) const { return ix == 0 || iy == 0 || ix == n - 1 || iy == n - 1; }
    // Local flat coordinates (u, v) of node (ix, iy); the plate is centred on its translation.
    double local_u(int ix) const { return ix * spacing - half_width(); }
    double local_v(int iy) const { return iy * spacing - half_width(); }
    // Rx(theta_x)·(u, v, w) + translation.
    Vec3 to_world(double u, double v, double w) const;
    Vec3 flat_position(int ix, int iy) const { return to_world(local_u(ix), local_v(iy), 0.0); }
    Vec3 normal() const { return to_world(0, 0, 1) - translation; }  // Rx(theta_x)·ẑ
    // Local coordinates of a world point: the inverse of to_world.
    Vec3 to_local(const Vec3& world) const;
    // Whether a point in local coordinates (to_local) lies outside the plate's square, grown by
    // `margin` (m) on every side: outside the net's footprint along its normal.
    bool outside_footprint(const Vec3& local, double margin = 0) const {
        return std::abs(local.x()) > half_width() + margin || std::abs(local.y()) > half_width() + margin;
    }
    // Whether a ball of this radius (m) fits through a cell of the flat net: the cell's four corner
    // nodes lie spacing/√2 from its centre, and the links do not touch the ball.
    bool fits_through_a_cell(double radius) const {
        const double half_cell = spacing / 2.0;
        return radius * radius <= 2.0 * half_cell * half_cell;
    }
};

// Frictionless point-mass ball with a radius, pushed out of nodes by a penalty spring.
struct BallSpec {
    double mass = 1.0;  // kg (> 0; a case with ball_mass 0 has no ball)
    double radius = 2.0;  // m
    Vec3 position = Vec3(0, 0, 7);  // centre at t = 0 (m)
    Vec3 velocity = Vec3::Zero();  // velocity at release (m/s)
    double release_time = 0.0;  // held fixed before this time (s)
    double contact_stiffness = 1e5;  // penalty stiffness (N/m)
};

struct Scene {
    std::vector<TrampolineSpec> trampolines;
    std::optional<BallSpec> ball;
    double gravity = 9.8;  // m/s², acting along −z

    int total_nodes() const;
    // Index of the first node of trampoline t in the concatenated node arrays.
    int node_offset(int trampoline) const;
    // "node <id> of trampoline <t>" for a node index into the concatenated arrays.
    std::string describe_node(int global_index) const;
};

// The local error tolerance of an error-controlled integrator (docs/integrators.md): relative to
// a component of the state above 1 (m, m/s), absolute below.
inline constexpr double kDefaultTolerance = 1e-6;
// The loosest tolerance accepted: above it the estimate stops describing the error across a
// contact (the seed drop with a 10 kg ball on a 1e6 N/m penalty gains 247 times its energy at
// tolerance 1 and 1.9 times at 0.1, 1e-12 at 1e-2; tramp validate --case seed_drop --set
// integrator=adaptive --set tolerance=… --set ball_mass=10 --set contact_stiffness=1e6 --set duration=10).
inline constexpr double kLoosestTolerance = 1e-2;

// What an integrator that chooses its own steps spent on a run (docs/metrics.md, `steps_taken`,
// `force_evaluations`).
struct IntegratorWork {
    long steps = 0;  // accepted steps
    long force_evaluations = 0;  // of every trial, accepted or not
};

// How a run is stepped: shared by every dynamic engine.
struct RunSettings {
    double dt = 1e-3;  // s
    double duration = 3.0;  // s
    std::string integrator = "symplectic_euler";
    double tolerance = kDefaultTolerance;  // of an error-controlled integrator; the others ignore it
    // Off only to measure where a scheme really goes unstable (stability maps, tests of the
    // blow-up guard); every user-facing run keeps the estimate enforced.
    bool enforce_stability_estimate = true;
    // Threads for one large net's force and update loops (OpenMP); results are the same bits for
    // any count, since every loop is element-wise.
    int threads = 1;
};

// A scene parameter outside its domain, named as the case tables name it (a scenes.csv or
// cases.csv column: "spacing", "ball_x", …), so the loader points at the cell without reading
// the message. what() is the rule and, for a trampoline's parameter, "(trampoline i)".
class InvalidParameter : public std::invalid_argument {
public:
    InvalidParameter(std::string parameter, std::string rule, int trampoline = -1);
    const std::string& parameter() const { return parameter_; }
    const std::string& rule() const { return rule_; }  // "spacing must be > 0"
    int trampoline() const { return trampoline_; }  // −1 for a parameter of the case

private:
    std::string parameter_, rule_;
    int trampoline_;
};

// Throws InvalidParameter for the first value outside its domain.
void validate_scene(const Scene& scene);

}  // namespace tramp
