// The dynamic state of a scene: every node of every trampoline (structure of arrays, trampoline t
// occupies [Scene::node_offset(t), +n²)), and the ball.
#pragma once

#include "core/scene.hpp"

#include <Eigen/Core>

namespace tramp {

struct NodeArrays {
    Eigen::ArrayXd x, y, z;
    void resize(int count) {
        x.resize(count);
        y.resize(count);
        z.resize(count);
    }
    void set_zero() {
        x.setZero();
        y.setZero();
        z.setZero();
    }
    Vec3 at(int i) const { return Vec3(x[i], y[i], z[i]); }
    void set(int i, const Vec3& v) {
        x[i] = v.x();
        y[i] = v.y();
        z[i] = v.z();
    }
    int size() const { return static_cast<int>(x.size()); }
    // No NaN or infinity in any component; a vectorised pass (Eigen's allFinite is element by
    // element, and the engine's blow-up guard calls this on every net every 16 steps).
    bool all_finite() const;
};

struct State {
    double time = 0.0;  // s
    NodeArrays position;  // m
    NodeArrays velocity;  // m/s
    Vec3 ball_position = Vec3::Zero();
    Vec3 ball_velocity = Vec3::Zero();
};

// All nodes at rest at their flat positions, the ball at its start position and at rest
// (its velocity is given to it at release).
State initial_state(const Scene& scene);

// Flat (t = 0) positions of every node, in the same layout as State::position.
NodeArrays flat_positions(const Scene& scene);

}  // namespace tramp
