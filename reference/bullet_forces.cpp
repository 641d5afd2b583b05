// Engine `bullet`'s penalty ball and explicit link dashpot as Bullet forces (see the header).
#include "reference/bullet_forces.hpp"

#include <cmath>

namespace tramp::bullet {

PenaltyBallForce::PenaltyBallForce(const btRigidBody& ball, double radius, double contact_stiffness)
    : ball_(ball), radius_(radius), contact_stiffness_(contact_stiffness) {}

btVector3 PenaltyBallForce::prepare() {
    pushes_.clear();
    const btVector3 centre = ball_.getWorldTransform().getOrigin();  // start of the step
    const double radius_squared = radius_ * radius_;
    btVector3 on_ball(0, 0, 0);
    for (int b = 0; b < m_softBodies.size(); ++b) {
        btSoftBody& net = *m_softBodies[b];
        for (int i = 0; i < net.m_nodes.size(); ++i) {
            btSoftBody::Node& node = net.m_nodes[i];
            const btVector3 out = node.m_x - centre;  // from the centre to the node
            const double distance_squared = out.length2();
            if (distance_squared > radius_squared) continue;
            const double distance = std::sqrt(distance_squared);
            // A node exactly at the centre has no direction to be pushed in; docs/physics.md's force is
            // undefined there, so it gets none (it cannot stay there: any other node moves it).
            if (distance == 0) continue;
            // k_c·(r − d)·(X − C)/d: outward along the line of centres, zero at d = r.
            const btVector3 push = out * (contact_stiffness_ * (radius_ - distance) / distance);
            on_ball -= push;
            // A fixed node (inverse mass 0) pushes the ball back but never moves. Bullet would
            // multiply its force by m_im = 0 anyway; leaving it out says so.
            if (node.m_im > 0) pushes_.push_back({&node, push});
        }
    }
    return on_ball;
}

void PenaltyBallForce::addScaledExplicitForce(btScalar scale, TVStack& force) {
    ++calls_;
    // node->index is the node's slot in the solver's arrays, assigned by Bullet at the start of
    // the step (so it is read here, not in prepare()).
    for (const Push& p : pushes_) force[p.node->index] += scale * p.force;
}

void LinkDashpotForce::addScaledExplicitForce(btScalar scale, TVStack& force) {
    for (int b = 0; b < m_softBodies.size(); ++b) {
        btSoftBody& net = *m_softBodies[b];
        for (int j = 0; j < net.m_links.size(); ++j) {
            const btSoftBody::Link& link = net.m_links[j];
            const btSoftBody::Node& a = *link.m_n[0];
            const btSoftBody::Node& c = *link.m_n[1];
            const btVector3 along = c.m_x - a.m_x;
            const double length = along.length();
            // A link of zero length has no direction, and dL/dt is undefined there.
            if (length == 0) continue;
            const btVector3 unit = along / length;
            const double rate = (c.m_v - a.m_v).dot(unit);  // dL/dt (m/s)
            // Tension damping·dL/dt pulls both ends together while the link lengthens.
            const btVector3 pull = unit * (scale * damping_ * rate);
            force[a.index] += pull;
            force[c.index] -= pull;
        }
    }
}

}  // namespace tramp::bullet
