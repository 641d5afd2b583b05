// The equations of motion of docs/physics.md, written again on Eigen: links with their dashpots,
// gravity on free nodes and on a released ball, the penalty contact on every node (free or fixed),
// a held ball that pushes the nodes but does not move. The state is one vector (Odeint's): every
// node's position, then every node's velocity (3 per node, x y z), the ball's centre, its velocity.
#pragma once

#include "independent/net_layout.hpp"

#include <Eigen/Core>

#include <optional>
#include <vector>

namespace tramp::independent {

using StateVector = std::vector<double>;

// Where each part of a StateVector lies.
struct StateLayout {
    int nodes;
    int size() const { return 6 * nodes + 6; }
    int velocity_offset() const { return 3 * nodes; }
    int ball_offset() const { return 6 * nodes; }
    int ball_velocity_offset() const { return 6 * nodes + 3; }
};

// The ball of docs/physics.md: a point mass with a radius, pushed out of nodes by a penalty spring.
struct Ball {
    double mass;  // kg
    double radius;  // m
    double contact_stiffness;  // N/m
};

// The right-hand side dy/dt of the scene, for a held or a released ball.
class Derivative {
public:
    Derivative(const NetLayout& layout, std::optional<Ball> ball, double gravity)
        : layout_(layout), ball_(ball), gravity_(gravity), force_(3, layout.nodes) {}
    void set_ball_free(bool free) { ball_free_ = free; }
    // Odeint's system: dydt = f(y); the physics does not depend on t.
    void operator()(const StateVector& y, StateVector& dydt, double t);

private:
    void add_links(const double* x, const double* u);
    Eigen::Vector3d add_contact(const double* x, const Eigen::Vector3d& centre);

    const NetLayout& layout_;
    std::optional<Ball> ball_;
    double gravity_;  // m/s², along −z
    bool ball_free_ = false;
    Eigen::Matrix3Xd force_;  // N on each node, reused between calls
};

}  // namespace tramp::independent
