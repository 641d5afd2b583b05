// Internal to reference/: the pieces the Bullet engine is assembled from. This header includes
// Bullet, so only reference/*.cpp may include it (they are compiled with
// -DBT_USE_DOUBLE_PRECISION from pkg-config's bullet-float64).
#pragma once

#include "core/scene.hpp"
#include "reference/bullet_engine.hpp"

// GCC reports -Wmaybe-uninitialized from inside Bullet's inline templates (btAlignedObjectArray
// copied in btModifiedGramSchmidt) wherever they are inlined; the code is Bullet's, not ours.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <BulletSoftBody/btDeformableBodySolver.h>
#include <BulletSoftBody/btDeformableGravityForce.h>
#include <BulletSoftBody/btDeformableMassSpringForce.h>
#include <BulletSoftBody/btDeformableMultiBodyConstraintSolver.h>
#include <BulletSoftBody/btDeformableMultiBodyDynamicsWorld.h>
#include <BulletSoftBody/btSoftBody.h>
#include <BulletSoftBody/btSoftBodyRigidBodyCollisionConfiguration.h>
#include <btBulletDynamicsCommon.h>
#pragma GCC diagnostic pop

#include <memory>

namespace tramp::bullet {

inline btVector3 to_bt(const Vec3& v) { return btVector3(v.x(), v.y(), v.z()); }
inline Vec3 from_bt(const btVector3& v) { return Vec3(v.x(), v.y(), v.z()); }

// One trampoline as a soft body: node ix + n*iy at TrampolineSpec::flat_position(ix, iy) with
// mass node_mass (boundary nodes fixed: inverse mass 0), the 2n(n−1) four-neighbour links, node
// contact with rigid bodies only (SDF_RD | SDF_RDN), frictionless, never deactivated. Rest
// lengths are pinned to spec.rest_length (see pin_link_rest_length). Not yet in a world.
std::unique_ptr<btSoftBody> make_net(btSoftBodyWorldInfo& world_info, const TrampolineSpec& spec,
                                     const BulletSettings& settings);

// Sets every link's rest length to rest_length (m) so that it survives the first step. Bullet's
// deformable solver calls updateConstants() on its first step while m_bUpdateRtCst is set, and
// that resets every rest length to the current length (rest length 0 would silently become the
// spacing). So: run updateConstants() now, overwrite m_rl and m_c1 = m_rl², clear the flag.
// setMass, setTotalMass, appendLink and appendFace set the flag again: call this last.
void pin_link_rest_length(btSoftBody& net, double rest_length);

// The ball: a frictionless, undamped sphere that cannot spin (zero inverse inertia: our ball is a
// point mass, so no contact impulse may go into rotation). While held it is a static body, so it
// cannot move but still pushes nodes; release() turns it into a dynamic body of the case's mass
// with the case's release velocity. Gravity reaches it from world->setGravity once dynamic.
//
// Bullet touches a node once its distance to the sphere is below the net's collision margin and
// then holds it on that skin. The sphere is therefore made collision_margin smaller than
// ball_radius: Bullet's contact surface is then |X − C| = ball_radius, the surface on which
// spec §2 and count_contacts() put contact. With the full radius, a node Bullet rests on would
// sit just outside ball_radius and count_contacts() would see no contact at all.
class Ball {
public:
    Ball(const BallSpec& spec, double collision_margin);
    // Adds the held ball to the world; the ball must outlive the world.
    void add_to(btDeformableMultiBodyDynamicsWorld& world);
    void release(btDeformableMultiBodyDynamicsWorld& world);
    bool released() const { return released_; }
    void stop();  // zero linear and angular velocity
    Vec3 position() const { return from_bt(body_->getWorldTransform().getOrigin()); }
    Vec3 velocity() const { return from_bt(body_->getLinearVelocity()); }
    bool is_dynamic() const { return !body_->isStaticOrKinematicObject(); }

private:
    BallSpec spec_;
    std::unique_ptr<btSphereShape> shape_;
    std::unique_ptr<btRigidBody> body_;
    bool released_ = false;
};

}  // namespace tramp::bullet
