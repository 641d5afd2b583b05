// Internal to reference/ (includes Bullet): engine `bullet`'s own forces in Bullet's force API,
// written here from docs/physics.md, not taken from model/, so that a bug in the model's contact or
// dashpot cannot hide in both engines.
//
// How Bullet's explicit scheme uses a btDeformableLagrangianForce (Bullet 3.24,
// btDeformableBackwardEulerObjective): once per step, before any velocity changes,
// addScaledExplicitForce(dt, f) of every force in the solver's list adds dt·F into f[node.index],
// and then v += f/m for every node with m > 0 (fixed nodes, inverse mass 0, never move). Later in
// the step addScaledDampingForce and the differentials feed the implicit damping solve; an
// explicit force must leave them empty or it is integrated a second time. addScaledForces is
// called only by the implicit scheme (never used here) and, whatever the scheme, for a force of
// the mouse-picking type (which is why a force of that type acts twice).
#pragma once

#include "reference/bullet_parts.hpp"

#include <vector>

namespace tramp::bullet {

// Force types for our forces. Bullet uses the type for two things: world->addForce merges a
// force into one already listed with the same type (a penalty force typed as gravity or mass
// spring is silently dropped: the gravity or link force takes the net and ours never runs), and
// the backward-Euler objective treats BT_GRAVITY_FORCE and BT_MOUSE_PICKING_FORCE specially (the
// mouse type is integrated implicitly on top of the explicit call: the force acts twice, the
// ball never leaves the net). The types below belong to Bullet's volumetric FEM forces, which
// no trampoline uses, so neither special case applies; the forces are registered directly in
// the solver's list anyway (World::add_force), never through world->addForce.
constexpr btDeformableLagrangianForceType kPenaltyForceType = BT_LINEAR_ELASTICITY_FORCE;
constexpr btDeformableLagrangianForceType kDashpotForceType = BT_NEOHOOKEAN_FORCE;

// Base for a force that is explicit and nothing else: every implicit hook is empty.
class ExplicitForce : public btDeformableLagrangianForce {
public:
    void addScaledForces(btScalar, TVStack&) override {}
    void addScaledDampingForce(btScalar, TVStack&) override {}
    void addScaledDampingForceDifferential(btScalar, const TVStack&, TVStack&) override {}
    void buildDampingForceDifferentialDiagonal(btScalar, TVStack&) override {}
    void addScaledElasticForceDifferential(btScalar, const TVStack&, TVStack&) override {}
};

// The penalty ball of docs/physics.md on every node of every net it is registered with: a node at X with
// d = |X − C| ≤ r is pushed by k_c·(r − d)·(X − C)/d, the ball by the opposite force. prepare()
// finds the contacts for the ball where the rigid body is at the start of the step and returns the
// ball's share; Bullet then adds the nodes' share through addScaledExplicitForce during the step.
// Fixed nodes push the ball but take no force (they never move).
class PenaltyBallForce final : public ExplicitForce {
public:
    PenaltyBallForce(const btRigidBody& ball, double radius, double contact_stiffness);

    // Reads the ball's centre from the rigid body, finds every node within the radius from the
    // nodes' positions m_x (both as at the start of the step) and returns the sum of the forces
    // on the ball (N).
    btVector3 prepare();
    void addScaledExplicitForce(btScalar scale, TVStack& force) override;
    btDeformableLagrangianForceType getForceType() override { return kPenaltyForceType; }

    long calls() const { return calls_; }  // addScaledExplicitForce calls
    int pushed_nodes() const { return static_cast<int>(pushes_.size()); }  // free nodes in contact

private:
    struct Push {
        btSoftBody::Node* node;
        btVector3 force;  // N, on the node
    };
    const btRigidBody& ball_;
    double radius_;  // m
    double contact_stiffness_;  // N/m
    std::vector<Push> pushes_;  // free nodes in contact at the start of this step
    long calls_ = 0;
};

// The link dashpot of docs/physics.md, explicit: damping·(dL/dt) along every link of one net, from the
// positions and velocities at the start of the step (Bullet calls addScaledExplicitForce before
// it changes any velocity), so that with btDeformableMassSpringForce's own damping 0 the step is
// symplectic_euler.
class LinkDashpotForce final : public ExplicitForce {
public:
    explicit LinkDashpotForce(double damping) : damping_(damping) {}
    void addScaledExplicitForce(btScalar scale, TVStack& force) override;
    btDeformableLagrangianForceType getForceType() override { return kDashpotForceType; }

private:
    double damping_;  // N·s/m
};

}  // namespace tramp::bullet
