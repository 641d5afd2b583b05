// The Bullet world both engines step: solvers, one soft body per trampoline with its link and
// gravity forces, the ball.
#include "core/release.hpp"
#include "reference/bullet_parts.hpp"

#include <stdexcept>

namespace tramp::bullet {

namespace {

constexpr int kSdfHashBuckets = 262103;  // a prime near 2^18

// Engine `bullet`'s collision groups: nets in group 1 colliding with group 1, the ball in group 2
// colliding with group 2. The broadphase pairs two bodies only if each one's group is in the
// other's mask, so a net and the ball are never paired and Bullet's node–rigid contact never
// runs (docs/engines.md: with groups the margin and voxel size stop mattering and the sideways kick of
// the signed-distance field disappears).
constexpr CollisionFilter kNetFilter{1, 1};
constexpr CollisionFilter kBallFilter{2, 2};

}  // namespace

World::World(const Scene& scene, const WorldOptions& options) {
    constraint_solver_.setDeformableSolver(&deformable_solver_);
    world_ = std::make_unique<btDeformableMultiBodyDynamicsWorld>(&dispatcher_, &broadphase_, &constraint_solver_,
                                                                  &collision_config_, &deformable_solver_);
    // Explicit scheme (Bullet's default, stated here because it matters): elastic, gravity and
    // our own explicit forces from the state at t, link damping (if any in
    // btDeformableMassSpringForce) implicit, then positions with the new velocity.
    // setImplicit(true) froze the net or gained energy (docs/engines.md).
    world_->setImplicit(false);

    const btVector3 gravity(0, 0, -scene.gravity);  // m/s²
    world_->setGravity(gravity);  // the ball (and the deformable solver)
    btSoftBodyWorldInfo& info = world_->getWorldInfo();
    info.m_gravity = gravity;
    if (options.bullet_contact) {
        // Bullet's sparse SDF hashes its cells into 2383 buckets and never frees a cell in this
        // world, so with many nodes near the sphere every lookup walks a long chain (that walk
        // was 60% of the run time of a 41×41 net at 0.1 m spacing). A table of ~2^18 buckets
        // (2 MB) keeps lookups short; the 256k-cell cap after which Bullet rebuilds the field is
        // kept. Without Bullet's contact the field is never queried.
        info.m_sparsesdf.Initialize(kSdfHashBuckets);
        info.m_sparsesdf.setDefaultVoxelsz(options.sdf_voxel_size);  // Initialize reset it to 0.25
        info.m_sparsesdf.Reset();  // the voxel size takes effect on Reset
    }

    auto gravity_force = std::make_unique<btDeformableGravityForce>(gravity);  // the nodes
    for (const TrampolineSpec& spec : scene.trampolines) {
        nets_.push_back(make_net(info, spec, options.collision_margin));
        btSoftBody* net = nets_.back().get();
        if (options.bullet_contact)
            world_->addSoftBody(net);
        else
            world_->addSoftBody(net, kNetFilter.group, kNetFilter.mask);
        // One gravity force shared by every net: world->addForce finds it by its type and adds
        // the net to it (all nets feel the same g, so merging is what we want here).
        world_->addForce(net, gravity_force.get());
    }
    forces_.push_back(std::move(gravity_force));
    for (std::size_t t = 0; t < nets_.size(); ++t) {
        const TrampolineSpec& spec = scene.trampolines[t];
        // Spring-dashpot per link in N/m and N·s/m; `true` damps along the link, as docs/physics.md.
        // Not world->addForce: it merges forces of the same type, so every trampoline after the
        // first would get the first one's stiffness and damping. Registered directly.
        const double damping = options.bullet_link_damping ? spec.damping : 0.0;
        link_forces_.push_back(add_force(std::make_unique<btDeformableMassSpringForce>(spec.stiffness, damping, true),
                                         static_cast<int>(t)));
    }
    if (scene.ball) {
        ball_ = std::make_unique<Ball>(*scene.ball, options.ball_shape_radius,
                                       options.bullet_contact ? std::nullopt : std::optional(kBallFilter));
        ball_->add_to(*world_);
    }
}

void World::register_force(btDeformableLagrangianForce& force) {
    force.setIndices(deformable_solver_.getIndices());
    deformable_solver_.getLagrangianForceArray()->push_back(&force);
}

void World::release_if_due(double t, double dt) {
    if (ball_ && !ball_->released() && ball_free_for_step(t, ball_->spec().release_time, dt)) ball_->release(*world_);
}

void World::release_ball_now() {
    if (ball_) ball_->release(*world_);
}

void World::copy_to(State& state) const {
    int offset = 0;
    for (const auto& net : nets_) {
        for (int i = 0; i < net->m_nodes.size(); ++i) {
            state.position.set(offset + i, from_bt(net->m_nodes[i].m_x));
            state.velocity.set(offset + i, from_bt(net->m_nodes[i].m_v));
        }
        offset += net->m_nodes.size();
    }
    if (ball_) {
        state.ball_position = ball_->position();
        state.ball_velocity = ball_->velocity();
    }
}

void World::remove_kinetic_energy() {
    for (auto& net : nets_)
        for (int i = 0; i < net->m_nodes.size(); ++i) {
            // m_vn is the solver's copy of the velocity at the start of a step; keep both equal.
            net->m_nodes[i].m_v.setZero();
            net->m_nodes[i].m_vn.setZero();
        }
    if (ball_) ball_->stop();
}

BulletIntrospection World::introspect() const {
    BulletIntrospection out;
    for (const auto& net : nets_) {
        for (int i = 0; i < net->m_links.size(); ++i) out.link_rest_length.push_back(net->m_links[i].m_rl);
        for (int i = 0; i < net->m_nodes.size(); ++i) out.node_inverse_mass.push_back(net->m_nodes[i].m_im);
        out.bullet_node_contacts += net->m_nodeRigidContacts.size();
    }
    out.ball_is_dynamic = ball_ && ball_->is_dynamic();
    // getLagrangianForceArray is not const in Bullet; it only hands out the array.
    auto& solver = const_cast<btDeformableBodySolver&>(deformable_solver_);
    const auto& forces = *solver.getLagrangianForceArray();
    for (int i = 0; i < forces.size(); ++i) out.force_types.push_back(forces[i]->getForceType());
    return out;
}

}  // namespace tramp::bullet

namespace tramp {

BulletIntrospection introspect_bullet_engine(const Engine& engine) {
    const auto* bullet = dynamic_cast<const bullet::BulletEngineBase*>(&engine);
    if (!bullet) throw std::invalid_argument("introspect_bullet_engine: not a Bullet engine");
    return bullet->introspect();
}

}  // namespace tramp
