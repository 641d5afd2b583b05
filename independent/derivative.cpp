#include "independent/derivative.hpp"

#include <cmath>

namespace tramp::independent {

namespace {

using ConstPoints = Eigen::Map<const Eigen::Matrix3Xd>;

}  // namespace

// T = k·(L − L0) + c·dL/dt along d = X_j − X_i; +T·d/L on i, −T·d/L on j. A link of zero length has
// no direction and no force.
void Derivative::add_links(const double* x, const double* u) {
    const ConstPoints position(x, 3, layout_.nodes), velocity(u, 3, layout_.nodes);
    for (const Link& link : layout_.links) {
        const Eigen::Vector3d d = position.col(link.j) - position.col(link.i);
        const double length = d.norm();
        if (length == 0) continue;
        const Eigen::Vector3d direction = d / length;
        const double stretch_rate = direction.dot(velocity.col(link.j) - velocity.col(link.i));
        const double tension = link.stiffness * (length - link.rest_length) + link.damping * stretch_rate;
        force_.col(link.i) += tension * direction;
        force_.col(link.j) -= tension * direction;
    }
}

// k_c·(R − D)·(X − C)/D on every node within the radius (D ≤ R); the ball takes the opposite sum,
// which it returns. A node at the centre has no direction and no push.
Eigen::Vector3d Derivative::add_contact(const double* x, const Eigen::Vector3d& centre) {
    const ConstPoints position(x, 3, layout_.nodes);
    Eigen::Vector3d on_ball = Eigen::Vector3d::Zero();
    for (int i = 0; i < layout_.nodes; ++i) {
        const Eigen::Vector3d away = position.col(i) - centre;
        const double distance = away.norm();
        if (distance > ball_->radius || distance == 0) continue;
        const Eigen::Vector3d push = ball_->contact_stiffness * (ball_->radius - distance) / distance * away;
        force_.col(i) += push;
        on_ball -= push;
    }
    return on_ball;
}

void Derivative::operator()(const StateVector& y, StateVector& dydt, double) {
    const StateLayout at{layout_.nodes};
    const double* x = y.data();
    const double* u = y.data() + at.velocity_offset();
    force_.setZero();
    force_.row(2) = -gravity_ * layout_.mass.transpose();
    add_links(x, u);
    Eigen::Vector3d on_ball = Eigen::Vector3d::Zero();
    if (ball_)
        on_ball =
            add_contact(x, Eigen::Vector3d(y[at.ball_offset()], y[at.ball_offset() + 1], y[at.ball_offset() + 2]));
    Eigen::Map<Eigen::Matrix3Xd>(dydt.data(), 3, layout_.nodes) = ConstPoints(u, 3, layout_.nodes);
    Eigen::Map<Eigen::Matrix3Xd>(dydt.data() + at.velocity_offset(), 3, layout_.nodes) =
        force_ * layout_.inverse_mass.asDiagonal();
    for (int k = 0; k < 3; ++k) {
        const bool moves = ball_ && ball_free_;
        dydt[at.ball_offset() + k] = moves ? y[at.ball_velocity_offset() + k] : 0.0;
        const double weight = k == 2 ? -gravity_ : 0.0;
        dydt[at.ball_velocity_offset() + k] = moves ? on_ball[k] / ball_->mass + weight : 0.0;
    }
}

}  // namespace tramp::independent
