// The ball as a Bullet rigid sphere: static while held, dynamic from release on.
#include "reference/bullet_parts.hpp"

namespace tramp::bullet {

namespace {
// Zero local inertia gives zero inverse inertia (Bullet inverts only non-zero components): the
// sphere cannot spin, like our point-mass ball, and the contact solver's impulse matrices see
// no rotational compliance.
const btVector3 kNoSpin(0, 0, 0);
}  // namespace

Ball::Ball(const BallSpec& spec, double shape_radius, std::optional<CollisionFilter> filter)
    : spec_(spec), filter_(filter), shape_(std::make_unique<btSphereShape>(shape_radius)) {
    // Mass 0 makes a static body: held, it cannot move (but nodes still collide with it when
    // Bullet's contact is on).
    btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, shape_.get(), kNoSpin);
    info.m_startWorldTransform.setIdentity();
    info.m_startWorldTransform.setOrigin(to_bt(spec.position));
    info.m_friction = 0;  // frictionless contact (the net's kDF is 0 as well)
    info.m_rollingFriction = 0;
    info.m_spinningFriction = 0;
    info.m_restitution = 0;  // unused by node contact; stated so nobody expects a bounce
    info.m_linearDamping = 0;  // no air drag in docs/physics.md
    info.m_angularDamping = 0;
    body_ = std::make_unique<btRigidBody>(info);
    body_->setActivationState(DISABLE_DEACTIVATION);
}

void Ball::add_to(btDeformableMultiBodyDynamicsWorld& world) {
    if (filter_)
        world.addRigidBody(body_.get(), filter_->group, filter_->mask);
    else
        world.addRigidBody(body_.get());  // Bullet's default filter for a static or dynamic body
}

void Ball::release(btDeformableMultiBodyDynamicsWorld& world) {
    if (released_) return;
    // The world files a body as static or dynamic when it is added (broadphase filter group,
    // list of bodies that get gravity and are integrated), so take it out, change it, put it back.
    world.removeRigidBody(body_.get());
    body_->setMassProps(spec_.mass, kNoSpin);  // clears CF_STATIC_OBJECT for a mass > 0
    body_->updateInertiaTensor();
    body_->setLinearVelocity(to_bt(spec_.velocity));  // m/s, the case's velocity at release
    body_->setAngularVelocity(btVector3(0, 0, 0));
    body_->forceActivationState(DISABLE_DEACTIVATION);
    // Back with its own collision filter, if any (the one-argument addRigidBody would file a
    // dynamic body in the default group and let engine `bullet`'s nets collide with it); this
    // also sets the body's gravity from world->setGravity.
    add_to(world);
    released_ = true;
}

void Ball::stop() {
    body_->setLinearVelocity(btVector3(0, 0, 0));
    body_->setAngularVelocity(btVector3(0, 0, 0));
}

}  // namespace tramp::bullet
