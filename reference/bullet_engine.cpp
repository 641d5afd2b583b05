// Engine `bullet`: owns the Bullet world, steps it by dt and copies Bullet's nodes and ball into
// a tramp::State after every step.
#include "reference/bullet_engine.hpp"

#include "reference/bullet_parts.hpp"

#include "core/release.hpp"

#include <stdexcept>
#include <vector>

namespace tramp {
namespace {

using bullet::from_bt;
using bullet::to_bt;

constexpr int kSdfHashBuckets = 262103;  // a prime near 2^18

class BulletEngine final : public Engine {
public:
    BulletEngine(const Scene& scene, const RunSettings& run, const BulletSettings& settings);
    BulletEngine(const BulletEngine&) = delete;
    BulletEngine& operator=(const BulletEngine&) = delete;

    std::string name() const override { return "bullet"; }
    void step() override;
    const State& state() const override { return state_; }
    const Scene& scene() const override { return scene_; }
    double dt() const override { return run_.dt; }
    void remove_kinetic_energy() override;
    void release_ball_now() override;
    // Bullet resolves contact at the velocity level and holds a touching node on a skin one
    // collision margin wide around |X − C| = ball_radius, a few µm on either side of it. Counting
    // only |X − C| ≤ ball_radius would miss a touch that Bullet made (an impact on a tilted net
    // went uncounted at dt = 1e-3), so a node inside that skin counts as in contact.
    ContactCount contacts() const override { return count_contacts(contact_scene_, state_); }

    BulletIntrospection introspect() const;

private:
    void copy_state();

    Scene scene_;
    Scene contact_scene_;  // scene_ with the ball radius grown by the collision margin
    RunSettings run_;
    State state_;
    long steps_ = 0;  // state time is steps_·dt, never a running sum

    // Members die in reverse order of declaration, also when the constructor throws. The world
    // comes last so it dies first: its destructor unregisters every body from the broadphase,
    // so bodies, forces, solvers and broadphase must all still exist then.
    btSoftBodyRigidBodyCollisionConfiguration collision_config_;
    btCollisionDispatcher dispatcher_{&collision_config_};
    btDbvtBroadphase broadphase_;
    btDeformableBodySolver deformable_solver_;
    btDeformableMultiBodyConstraintSolver constraint_solver_;
    std::unique_ptr<btDeformableGravityForce> gravity_force_;
    std::vector<std::unique_ptr<btDeformableMassSpringForce>> link_forces_;  // one per trampoline
    std::vector<std::unique_ptr<btSoftBody>> nets_;
    std::unique_ptr<bullet::Ball> ball_;
    std::unique_ptr<btDeformableMultiBodyDynamicsWorld> world_;
};

BulletEngine::BulletEngine(const Scene& scene, const RunSettings& run,
                           const BulletSettings& settings)
    : scene_(scene), contact_scene_(scene), run_(run) {
    validate_scene(scene_);
    if (contact_scene_.ball) contact_scene_.ball->radius += settings.collision_margin;
    if (!(run_.dt > 0)) throw std::invalid_argument("dt must be > 0");
    if (!(settings.collision_margin > 0)) throw std::invalid_argument("collision_margin must be > 0");
    if (!(settings.sdf_voxel_size > 0)) throw std::invalid_argument("sdf_voxel_size must be > 0");
    if (scene_.ball && !(settings.collision_margin < scene_.ball->radius))
        throw std::invalid_argument("collision_margin must be below ball_radius");

    constraint_solver_.setDeformableSolver(&deformable_solver_);
    world_ = std::make_unique<btDeformableMultiBodyDynamicsWorld>(
        &dispatcher_, &broadphase_, &constraint_solver_, &collision_config_, &deformable_solver_);
    // Explicit scheme (Bullet's default, stated here because it matters): elastic and gravity
    // forces from the state at t, link damping implicit, then positions with the new velocity.
    // setImplicit(true) froze the net or gained energy (bullet.md).
    world_->setImplicit(false);

    const btVector3 gravity(0, 0, -scene_.gravity);  // m/s²
    world_->setGravity(gravity);                       // the ball (and the deformable solver)
    btSoftBodyWorldInfo& info = world_->getWorldInfo();
    info.m_gravity = gravity;
    // Bullet's sparse SDF hashes its cells into 2383 buckets and never frees a cell in this
    // world, so with many nodes near the sphere every lookup walks a long chain (that walk was
    // 60% of the run time of a 41×41 net at 0.1 m spacing). A table of ~2^18 buckets (2 MB)
    // keeps lookups short; the 256k-cell cap after which Bullet rebuilds the field is kept.
    info.m_sparsesdf.Initialize(kSdfHashBuckets);
    info.m_sparsesdf.setDefaultVoxelsz(settings.sdf_voxel_size);  // Initialize reset it to 0.25
    info.m_sparsesdf.Reset();  // the voxel size takes effect on Reset

    gravity_force_ = std::make_unique<btDeformableGravityForce>(gravity);  // the nodes
    btAlignedObjectArray<btDeformableLagrangianForce*>& forces =
        *deformable_solver_.getLagrangianForceArray();
    for (const TrampolineSpec& spec : scene_.trampolines) {
        nets_.push_back(bullet::make_net(info, spec, settings));
        btSoftBody* net = nets_.back().get();
        world_->addSoftBody(net);
        world_->addForce(net, gravity_force_.get());  // one gravity force shared by every net
        // Spring-dashpot per link in N/m and N·s/m; `true` damps along the link, as spec §2.
        // Not world_->addForce: it merges forces of the same type, so every trampoline after
        // the first would get the first one's stiffness and damping. Register each directly.
        link_forces_.push_back(
            std::make_unique<btDeformableMassSpringForce>(spec.stiffness, spec.damping, true));
        btDeformableMassSpringForce* links = link_forces_.back().get();
        links->addSoftBody(net);
        links->setIndices(deformable_solver_.getIndices());
        forces.push_back(links);
    }
    if (scene_.ball) {
        ball_ = std::make_unique<bullet::Ball>(*scene_.ball, settings.collision_margin);
        ball_->add_to(*world_);
    }
    state_ = initial_state(scene_);
    copy_state();  // t = 0 as Bullet holds it, so a layout error shows before the first step
}

void BulletEngine::step() {
    const double t = steps_ * run_.dt;
    if (ball_ && !ball_->released() && ball_free_for_step(t, scene_.ball->release_time, run_.dt))
        ball_->release(*world_);
    world_->stepSimulation(run_.dt, 0);  // maxSubSteps 0: exactly one internal step of dt
    ++steps_;
    copy_state();
}

void BulletEngine::copy_state() {
    state_.time = steps_ * run_.dt;
    int offset = 0;
    for (const auto& net : nets_) {
        for (int i = 0; i < net->m_nodes.size(); ++i) {
            state_.position.set(offset + i, from_bt(net->m_nodes[i].m_x));
            state_.velocity.set(offset + i, from_bt(net->m_nodes[i].m_v));
        }
        offset += net->m_nodes.size();
    }
    if (ball_) {
        state_.ball_position = ball_->position();
        state_.ball_velocity = ball_->velocity();
    }
}

void BulletEngine::remove_kinetic_energy() {
    for (auto& net : nets_)
        for (int i = 0; i < net->m_nodes.size(); ++i) {
            // m_vn is the solver's copy of the velocity at the start of a step; keep both equal.
            net->m_nodes[i].m_v.setZero();
            net->m_nodes[i].m_vn.setZero();
        }
    if (ball_) ball_->stop();
    copy_state();
}

void BulletEngine::release_ball_now() {
    if (ball_) ball_->release(*world_);
}

BulletIntrospection BulletEngine::introspect() const {
    BulletIntrospection out;
    for (const auto& net : nets_) {
        for (int i = 0; i < net->m_links.size(); ++i) out.link_rest_length.push_back(net->m_links[i].m_rl);
        for (int i = 0; i < net->m_nodes.size(); ++i) out.node_inverse_mass.push_back(net->m_nodes[i].m_im);
    }
    out.ball_is_dynamic = ball_ && ball_->is_dynamic();
    return out;
}

}  // namespace

std::unique_ptr<Engine> make_bullet_engine(const Scene& scene, const RunSettings& run,
                                           const BulletSettings& settings) {
    return std::make_unique<BulletEngine>(scene, run, settings);
}

BulletIntrospection introspect_bullet_engine(const Engine& engine) {
    const auto* bullet = dynamic_cast<const BulletEngine*>(&engine);
    if (!bullet) throw std::invalid_argument("introspect_bullet_engine: not a Bullet engine");
    return bullet->introspect();
}

}  // namespace tramp
