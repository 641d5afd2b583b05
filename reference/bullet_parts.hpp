// Internal to reference/: the pieces both Bullet engines are assembled from. This header includes
// Bullet, so only reference/*.cpp may include it (they are compiled with
// -DBT_USE_DOUBLE_PRECISION from pkg-config's bullet-float64).
#pragma once

#include "core/engine.hpp"
#include "core/scene.hpp"
#include "core/state.hpp"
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
#include <optional>
#include <vector>

namespace tramp::bullet {

inline btVector3 to_bt(const Vec3& v) { return btVector3(v.x(), v.y(), v.z()); }
inline Vec3 from_bt(const btVector3& v) { return Vec3(v.x(), v.y(), v.z()); }

// One trampoline as a soft body: node ix + n*iy at TrampolineSpec::flat_position(ix, iy) with
// mass node_mass (boundary nodes fixed: inverse mass 0), the 2n(n−1) four-neighbour links, node
// contact with rigid bodies (SDF_RD | SDF_RDN; engine `bullet` keeps it from ever meeting the ball
// by collision groups), frictionless, never deactivated. Rest lengths are pinned to
// spec.rest_length (see pin_link_rest_length). Not yet in a world.
std::unique_ptr<btSoftBody> make_net(btSoftBodyWorldInfo& world_info, const TrampolineSpec& spec,
                                     double collision_margin);

// Sets every link's rest length to rest_length (m) so that it survives the first step. Bullet's
// deformable solver calls updateConstants() on its first step while m_bUpdateRtCst is set, and
// that resets every rest length to the current length (rest length 0 would silently become the
// spacing). So: run updateConstants() now, overwrite m_rl and m_c1 = m_rl², clear the flag.
// setMass, setTotalMass, appendLink and appendFace set the flag again: call this last.
void pin_link_rest_length(btSoftBody& net, double rest_length);

// Broadphase collision filter of a body: a pair collides only if each one's group is in the
// other's mask.
struct CollisionFilter {
    int group = 0;
    int mask = 0;
};

// The ball: a frictionless, undamped sphere that cannot spin (zero inverse inertia: our ball is a
// point mass, so no contact impulse may go into rotation). While held it is a static body, so it
// cannot move (engine `bullet_native`: but still pushes nodes); release() turns it into a dynamic
// body of the case's mass with the case's release velocity. Gravity reaches it from
// world->setGravity once dynamic.
class Ball {
public:
    // `filter`: the ball's collision group and mask; none: Bullet's default for its kind of body.
    Ball(const BallSpec& spec, double shape_radius, std::optional<CollisionFilter> filter);
    // Adds the held ball to the world; the ball must outlive the world.
    void add_to(btDeformableMultiBodyDynamicsWorld& world);
    void release(btDeformableMultiBodyDynamicsWorld& world);
    bool released() const { return released_; }
    void stop();  // zero linear and angular velocity
    Vec3 position() const { return from_bt(body_->getWorldTransform().getOrigin()); }
    Vec3 velocity() const { return from_bt(body_->getLinearVelocity()); }
    bool is_dynamic() const { return !body_->isStaticOrKinematicObject(); }
    const BallSpec& spec() const { return spec_; }
    btRigidBody& body() { return *body_; }
    const btRigidBody& body() const { return *body_; }

private:
    BallSpec spec_;
    std::optional<CollisionFilter> filter_;
    std::unique_ptr<btSphereShape> shape_;
    std::unique_ptr<btRigidBody> body_;
    bool released_ = false;
};

// How World builds the scene; each engine fills it.
struct WorldOptions {
    double collision_margin = 1e-3;  // soft-body margin (m)
    double ball_shape_radius = 0;  // the sphere's radius in Bullet (m)
    // Bullet's node–rigid contact between nets and ball. false: nets and ball are put in disjoint
    // collision groups (nets 1/1, ball 2/2), so the broadphase never pairs them.
    bool bullet_contact = true;
    double sdf_voxel_size = 1e-3;  // only read with bullet_contact
    // btDeformableMassSpringForce gets the case's damping (Bullet's implicit damper) or 0.
    bool bullet_link_damping = true;
};

// The Bullet world of one scene: solvers, nets, link and gravity forces, the ball. Both engines
// own one and add their own forces to it.
class World {
public:
    World(const Scene& scene, const WorldOptions& options);
    World(const World&) = delete;
    World& operator=(const World&) = delete;

    // Registers `force` on every net directly in the deformable solver's force list (never
    // world->addForce, which merges forces by type; see the README's traps). The world owns it.
    template <class Force>
    Force* add_force(std::unique_ptr<Force> force) {
        Force* raw = force.get();
        for (const auto& net : nets_) raw->addSoftBody(net.get());
        register_force(*raw);
        forces_.push_back(std::move(force));
        return raw;
    }
    // The same for a force on one net only.
    template <class Force>
    Force* add_force(std::unique_ptr<Force> force, int trampoline) {
        Force* raw = force.get();
        raw->addSoftBody(nets_[trampoline].get());
        register_force(*raw);
        forces_.push_back(std::move(force));
        return raw;
    }

    // Frees the ball for the step starting at t by core's release rule (core/release.hpp).
    void release_if_due(double t, double dt);
    void release_ball_now();
    void step(double dt) { world_->stepSimulation(dt, 0); }  // maxSubSteps 0: exactly one step of dt
    // Nodes and ball as Bullet holds them, into `state` (time is the caller's).
    void copy_to(State& state) const;
    void remove_kinetic_energy();
    BulletIntrospection introspect() const;

    const std::vector<std::unique_ptr<btSoftBody>>& nets() const { return nets_; }
    Ball* ball() { return ball_.get(); }
    const Ball* ball() const { return ball_.get(); }

private:
    void register_force(btDeformableLagrangianForce& force);

    // Members die in reverse order of declaration, also when the constructor throws. The world
    // comes last so it dies first: its destructor unregisters every body from the broadphase,
    // so bodies, forces, solvers and broadphase must all still exist then.
    btSoftBodyRigidBodyCollisionConfiguration collision_config_;
    btCollisionDispatcher dispatcher_{&collision_config_};
    btDbvtBroadphase broadphase_;
    btDeformableBodySolver deformable_solver_;
    btDeformableMultiBodyConstraintSolver constraint_solver_;
    std::vector<std::unique_ptr<btDeformableLagrangianForce>> forces_;
    std::vector<btDeformableMassSpringForce*> link_forces_;  // one per trampoline, in forces_
    std::vector<std::unique_ptr<btSoftBody>> nets_;
    std::unique_ptr<Ball> ball_;
    std::unique_ptr<btDeformableMultiBodyDynamicsWorld> world_;
};

// What the two engines share as Engines: introspection for the tests.
class BulletEngineBase : public Engine {
public:
    virtual BulletIntrospection introspect() const = 0;
};

}  // namespace tramp::bullet
