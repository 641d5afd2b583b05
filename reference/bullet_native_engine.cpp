// Engine `bullet_native`: the scene in Bullet's deformable world with Bullet's own node–rigid
// contact, as a Bullet user gets it: a velocity-level constraint (no restitution, no
// contact_stiffness), a labelled contact-law study. Steps the world by dt, copies Bullet's nodes
// and ball into a tramp::State after every step, and stops with an error when the ball passes
// through a fixed node, which this contact cannot prevent.
#include "reference/bullet_engine.hpp"
#include "reference/bullet_parts.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace tramp {
namespace {

const Scene& validated(const Scene& scene, const RunSettings& run, const BulletNativeSettings& settings) {
    validate_scene(scene);
    if (!(run.dt > 0)) throw std::invalid_argument("dt must be > 0");
    if (!(settings.collision_margin > 0)) throw std::invalid_argument("collision_margin must be > 0");
    if (!(settings.sdf_voxel_size > 0)) throw std::invalid_argument("sdf_voxel_size must be > 0");
    if (scene.ball && !(settings.collision_margin < scene.ball->radius))
        throw std::invalid_argument("collision_margin must be below ball_radius");
    if (!(settings.fixed_node_depth > 0 && settings.fixed_node_depth < 1))
        throw std::invalid_argument("fixed_node_depth must be in (0, 1)");
    return scene;
}

bullet::WorldOptions world_options(const Scene& scene, const BulletNativeSettings& settings) {
    bullet::WorldOptions o;
    o.bullet_contact = true;
    o.collision_margin = settings.collision_margin;
    o.sdf_voxel_size = settings.sdf_voxel_size;
    // Bullet touches a node once it is within the net's collision margin of the sphere and then
    // holds it on that skin, so the sphere is one margin smaller than ball_radius: Bullet's
    // contact surface is then |X − C| = ball_radius, where docs/physics.md and count_contacts() put it.
    // With the full radius, a node Bullet rests on would sit just outside ball_radius and
    // count_contacts() would see no contact at all.
    o.ball_shape_radius = scene.ball ? scene.ball->radius - settings.collision_margin : 0.0;
    o.bullet_link_damping = true;
    return o;
}

class BulletNativeEngine final : public bullet::BulletEngineBase {
public:
    BulletNativeEngine(const Scene& scene, const RunSettings& run, const BulletNativeSettings& settings)
        : scene_(validated(scene, run, settings)),
          contact_scene_(scene),
          run_(run),
          fixed_node_depth_(settings.fixed_node_depth),
          world_(scene_, world_options(scene_, settings)) {
        if (contact_scene_.ball) contact_scene_.ball->radius += settings.collision_margin;
        state_ = initial_state(scene_);
        copy_state();  // t = 0 as Bullet holds it, so a layout error shows before the first step
    }

    const EngineTraits& traits() const override { return engine_traits(EngineId::bullet_native); }
    const State& state() const override { return state_; }
    const Scene& scene() const override { return scene_; }
    double dt() const override { return run_.dt; }
    // Bullet resolves contact at the velocity level and holds a touching node on a skin one
    // collision margin wide around |X − C| = ball_radius, a few µm on either side of it. Counting
    // only |X − C| ≤ ball_radius would miss a touch that Bullet made (an impact on a tilted net
    // went uncounted at dt = 1e-3), so a node inside that skin counts as in contact.
    ContactCount contacts() const override { return count_contacts(contact_scene_, state_); }

    void step() override {
        world_.release_if_due(steps_ * run_.dt, run_.dt);
        world_.step(run_.dt);
        ++steps_;
        copy_state();
        check_fixed_nodes();
    }

    void remove_kinetic_energy() override {
        world_.remove_kinetic_energy();
        copy_state();
    }
    void release_ball_now() override { world_.release_ball_now(); }
    BulletIntrospection introspect() const override { return world_.introspect(); }

private:
    void copy_state() {
        state_.time = steps_ * run_.dt;  // never a running sum
        world_.copy_to(state_);
    }

    // Bullet's node–rigid contact leaves out nodes of inverse mass 0 (Bullet 3.24,
    // btDeformableContactProjection::setConstraints: "skip fixed points"), so a fixed node never
    // pushes the ball: the ball runs into the boundary unopposed (seed_offcentre: through the
    // fixed corner nodes near t = 8 s, +387% energy). The penalty law of docs/physics.md would push it back.
    // That is this engine's failure, not a result: stop with the time and the node.
    void check_fixed_nodes() const {
        if (!scene_.ball) return;
        const double radius = scene_.ball->radius;
        const double limit = radius * (1 - fixed_node_depth_);
        for (int t = 0; t < static_cast<int>(scene_.trampolines.size()); ++t) {
            const TrampolineSpec& spec = scene_.trampolines[t];
            const int offset = scene_.node_offset(t);
            for (int iy = 0; iy < spec.n; ++iy)
                for (int ix = 0; ix < spec.n; ++ix) {
                    if (!spec.is_boundary(ix, iy)) continue;
                    const int i = offset + ix + spec.n * iy;
                    const double distance = (state_.position.at(i) - state_.ball_position).norm();
                    if (distance >= limit) continue;
                    std::ostringstream what;
                    what << "engine bullet_native: at t = " << state_.time << " s the ball's centre is " << distance
                         << " m from fixed " << scene_.describe_node(i) << ", inside its radius " << radius
                         << " m by more than " << fixed_node_depth_ * 100
                         << "%: Bullet's node contact ignores fixed nodes, so the ball is passing "
                            "through the boundary (a failure of this engine; engine bullet pushes it back)";
                    throw std::runtime_error(what.str());
                }
        }
    }

    Scene scene_;
    Scene contact_scene_;  // scene_ with the ball radius grown by the collision margin
    RunSettings run_;
    double fixed_node_depth_;
    State state_;
    long steps_ = 0;
    bullet::World world_;
};

}  // namespace

std::unique_ptr<Engine> make_bullet_native_engine(const Scene& scene, const RunSettings& run,
                                                  const BulletNativeSettings& settings) {
    return std::make_unique<BulletNativeEngine>(scene, run, settings);
}

}  // namespace tramp
