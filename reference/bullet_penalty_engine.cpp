// Engine `bullet`: docs/physics.md's penalty ball inside Bullet's deformable world. The nets and the
// sphere are the ones engine `bullet_native` builds; Bullet's own node–rigid contact is off
// (collision groups), the penalty force acts on the nodes through PenaltyBallForce and on the
// ball as a velocity kick before each step.
#include "reference/bullet_engine.hpp"
#include "reference/bullet_forces.hpp"
#include "reference/bullet_parts.hpp"

#include <stdexcept>

namespace tramp {
namespace {

using bullet::from_bt;
using bullet::to_bt;

bullet::WorldOptions world_options(const Scene& scene, const BulletSettings& settings) {
    bullet::WorldOptions o;
    o.bullet_contact = false;
    // The sphere never meets a net in Bullet, so its shape only has to exist: the full radius.
    o.ball_shape_radius = scene.ball ? scene.ball->radius : 0.0;
    o.bullet_link_damping = settings.link_damping == BulletLinkDamping::bullet_implicit;
    return o;
}

const Scene& validated(const Scene& scene, const RunSettings& run) {
    validate_scene(scene);
    if (!(run.dt > 0)) throw std::invalid_argument("dt must be > 0");
    return scene;
}

class BulletPenaltyEngine final : public bullet::BulletEngineBase {
public:
    BulletPenaltyEngine(const Scene& scene, const RunSettings& run, const BulletSettings& settings)
        : scene_(validated(scene, run)), run_(run), world_(scene_, world_options(scene_, settings)) {
        if (settings.link_damping == BulletLinkDamping::explicit_dashpot)
            for (int t = 0; t < static_cast<int>(scene_.trampolines.size()); ++t)
                world_.add_force(std::make_unique<bullet::LinkDashpotForce>(scene_.trampolines[t].damping), t);
        if (scene_.ball)
            penalty_ = world_.add_force(std::make_unique<bullet::PenaltyBallForce>(
                world_.ball()->body(), scene_.ball->radius, scene_.ball->contact_stiffness));
        state_ = initial_state(scene_);
        copy_state();  // t = 0 as Bullet holds it, so a layout error shows before the first step
    }

    const EngineTraits& traits() const override { return engine_traits(EngineId::bullet); }
    const State& state() const override { return state_; }
    const Scene& scene() const override { return scene_; }
    double dt() const override { return run_.dt; }

    void step() override {
        world_.release_if_due(steps_ * run_.dt, run_.dt);
        if (penalty_) {
            // The contact force from the state at t: the nodes' share waits in the force for
            // Bullet's explicit pass; the ball's goes into its velocity now, v += dt·F/M, before
            // Bullet adds dt·g and moves it by dt·v (symplectic Euler, like every node).
            // Not applyCentralForce: in this world an applied force reaches the velocity twice
            // (once when Bullet integrates gravity and applied forces, once more in the rigid
            // solver's write-back), so a ball held up by exactly M·g rose at +g (docs/engines.md;
            // pinned by BulletEngine.BallFeelsContactForceOnce).
            const btVector3 on_ball = penalty_->prepare();
            bullet::Ball& ball = *world_.ball();
            if (ball.released()) {
                btRigidBody& body = ball.body();
                body.setLinearVelocity(body.getLinearVelocity() + on_ball * (run_.dt / scene_.ball->mass));
            }
        }
        world_.step(run_.dt);
        ++steps_;
        copy_state();
    }

    void remove_kinetic_energy() override {
        world_.remove_kinetic_energy();
        copy_state();
    }
    void release_ball_now() override { world_.release_ball_now(); }

    BulletIntrospection introspect() const override {
        BulletIntrospection out = world_.introspect();
        if (penalty_) {
            out.penalty_force_calls = penalty_->calls();
            out.penalty_nodes = penalty_->pushed_nodes();
        }
        return out;
    }

private:
    void copy_state() {
        state_.time = steps_ * run_.dt;  // never a running sum
        world_.copy_to(state_);
    }

    Scene scene_;
    RunSettings run_;
    State state_;
    long steps_ = 0;
    bullet::World world_;
    bullet::PenaltyBallForce* penalty_ = nullptr;  // owned by world_; null without a ball
};

}  // namespace

std::unique_ptr<Engine> make_bullet_engine(const Scene& scene, const RunSettings& run, const BulletSettings& settings) {
    return std::make_unique<BulletPenaltyEngine>(scene, run, settings);
}

}  // namespace tramp
