// Engine `mujoco`: owns MuJoCo's model and data, steps them by dt with mj_step and copies the
// nodes and the ball into a tramp::State after every step.
#include "mujoco/mujoco_engine.hpp"

#include "core/release.hpp"
#include "mujoco/mujoco_parts.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

namespace tramp {
namespace {

using mujoco_detail::DataPtr;
using mujoco_detail::ModelPtr;

std::string seconds_text(double t) {
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", t);
    return text;
}

class MujocoEngine final : public Engine {
public:
    MujocoEngine(const Scene& scene, const RunSettings& run, const MujocoSettings& settings);

    const EngineTraits& traits() const override { return engine_traits(EngineId::mujoco); }
    void step() override;
    const State& state() const override { return state_; }
    const Scene& scene() const override { return scene_; }
    double dt() const override { return run_.dt; }
    void remove_kinetic_energy() override;
    void release_ball_now() override;
    // contacts(): Engine's default, count_contacts() on the state (MuJoCo's contact distance is
    // |X − C| − ball_radius, so its contacts are exactly those nodes).

    MujocoIntrospection introspect() const;

private:
    void release();
    void hold_ball();
    void check_warnings() const;
    void copy_state();

    Scene scene_;
    RunSettings run_;
    MujocoSizes sizes_;
    State state_;
    NodeArrays flat_;  // t = 0 positions: a node's position is flat + its slide displacements
    long steps_ = 0;  // state time is steps_·dt, never a running sum
    bool released_ = false;
    ModelPtr model_;
    DataPtr data_;
    std::vector<int> node_qpos_;  // qpos address of each node's x slide (y, z follow), −1 if fixed
    int ball_body_ = -1;
    int ball_qpos_ = -1;
    int ball_dof_ = -1;
};

MujocoEngine::MujocoEngine(const Scene& scene, const RunSettings& run, const MujocoSettings& settings)
    : scene_(scene), run_(run) {
    validate_scene(scene_);
    if (!(run_.dt > 0) || !std::isfinite(run_.dt)) throw std::invalid_argument("dt must be > 0");
    mujoco_detail::integrator_option(run_.integrator);  // throws for an integrator MuJoCo lacks
    if (scene_.ball && !(scene_.ball->radius > 2 * mujoco_detail::kNodeGeomRadius))
        throw std::invalid_argument(
            "engine 'mujoco': ball_radius must be above 2e-6 m (the node geoms are 1e-6 m spheres)");
    if (const std::string why = mujoco_refusal(scene_, settings); !why.empty()) throw std::invalid_argument(why);
    sizes_ = mujoco_sizes(scene_, settings);

    model_ = mujoco_detail::load_mjcf(mujoco_detail::scene_mjcf(scene_, run_, sizes_));
    const mjModel& m = *model_;
    if (m.nbody != sizes_.nbody || m.nv != sizes_.nv || m.ntendon != sizes_.ntendon ||
        m.nconmax != sizes_.contact_capacity)
        throw std::logic_error("mujoco: the compiled model does not have the sizes computed from the scene");

    // Bodies are numbered as written: world 0, node i is body 1 + i, the ball comes last.
    const int nodes = scene_.total_nodes();
    node_qpos_.assign(nodes, -1);
    for (int i = 0; i < nodes; ++i) {
        const int body = 1 + i;
        if (m.body_jntnum[body] == 3)
            node_qpos_[i] = m.jnt_qposadr[m.body_jntadr[body]];
        else if (m.body_jntnum[body] != 0)
            throw std::logic_error("mujoco: a node body with neither 0 nor 3 joints");
    }
    if (scene_.ball) {
        ball_body_ = 1 + nodes;
        ball_qpos_ = m.jnt_qposadr[m.body_jntadr[ball_body_]];
        ball_dof_ = m.jnt_dofadr[m.body_jntadr[ball_body_]];
        mujoco_detail::calibrate_contact(*model_, scene_, ball_body_);
    }

    data_ = DataPtr(mj_makeData(model_.get()));
    if (!data_) throw std::runtime_error("mujoco: mj_makeData failed: " + mujoco_detail::last_warning());
    flat_ = flat_positions(scene_);
    state_ = initial_state(scene_);
    copy_state();  // t = 0 as MuJoCo holds it, so a layout error shows before the first step
}

void MujocoEngine::release() {
    for (int k = 0; k < 3; ++k) data_->qvel[ball_dof_ + k] = scene_.ball->velocity[k];  // m/s
    released_ = true;
}

// A held ball sits at its start (slide displacements 0) at rest. Set before a step, so every
// force of the step sees it there, and after, which undoes what gravity and contact did to it
// within the step. With Euler that is exact: the nodes' forces are all evaluated at the start of
// the step. With RK4 the stages 3 and 4 see the ball moved by dt²·a/4 (a its acceleration) before
// it is put back, which matters only if a held ball touches the net.
void MujocoEngine::hold_ball() {
    for (int k = 0; k < 3; ++k) {
        data_->qpos[ball_qpos_ + k] = 0.0;
        data_->qvel[ball_dof_ + k] = 0.0;
    }
}

void MujocoEngine::step() {
    const double t = steps_ * run_.dt;
    // core's release rule: free for the step starting at t once t reaches release_time.
    if (scene_.ball && !released_ && ball_free_for_step(t, scene_.ball->release_time, run_.dt)) release();
    const bool held = scene_.ball && !released_;
    if (held) hold_ball();
    mj_step(model_.get(), data_.get());
    check_warnings();
    if (held) hold_ball();
    ++steps_;
    copy_state();
}

// MuJoCo reports these only by counting: a full contact or constraint buffer drops contacts,
// a bad number resets the whole state to qpos0, and the run would go on as if nothing happened.
void MujocoEngine::check_warnings() const {
    const mjData& d = *data_;
    const std::string at = " at t = " + seconds_text((steps_ + 1) * run_.dt) + " s";
    if (d.warning[mjWARN_CONTACTFULL].number > 0)
        throw std::runtime_error("mujoco: contact buffer full" + at +
                                 ": the ball touched more than nconmax = " + std::to_string(model_->nconmax) +
                                 " nodes and MuJoCo dropped the rest (MujocoSettings::contact_capacity)");
    if (d.warning[mjWARN_CNSTRFULL].number > 0)
        throw std::runtime_error("mujoco: constraint buffer full" + at +
                                 ": more than njmax = " + std::to_string(model_->njmax) +
                                 " contact rows, MuJoCo dropped the contacts (MujocoSettings::contact_capacity)");
    for (int w : {mjWARN_BADQPOS, mjWARN_BADQVEL, mjWARN_BADQACC, mjWARN_INERTIA})
        if (d.warning[w].number > 0)
            throw std::runtime_error(
                "mujoco: MuJoCo found a bad number" + at + " (" + mujoco_detail::last_warning() +
                ") and reset its state: the run blew up, likely a dt too large for the stiffnesses");
}

void MujocoEngine::copy_state() {
    const mjtNum* q = data_->qpos;
    const mjtNum* v = data_->qvel;
    state_.time = steps_ * run_.dt;
    for (int i = 0; i < static_cast<int>(node_qpos_.size()); ++i) {
        const int a = node_qpos_[i];
        if (a < 0) continue;  // fixed: stays at its flat position and at rest, as initial_state set it
        const int dof = a;  // slide joints: one qpos per dof, laid out alike
        state_.position.x[i] = flat_.x[i] + q[a];
        state_.position.y[i] = flat_.y[i] + q[a + 1];
        state_.position.z[i] = flat_.z[i] + q[a + 2];
        state_.velocity.x[i] = v[dof];
        state_.velocity.y[i] = v[dof + 1];
        state_.velocity.z[i] = v[dof + 2];
    }
    if (scene_.ball) {
        state_.ball_position = scene_.ball->position + Vec3(q[ball_qpos_], q[ball_qpos_ + 1], q[ball_qpos_ + 2]);
        state_.ball_velocity = Vec3(v[ball_dof_], v[ball_dof_ + 1], v[ball_dof_ + 2]);
    }
}

void MujocoEngine::remove_kinetic_energy() {
    mju_zero(data_->qvel, model_->nv);
    copy_state();
}

void MujocoEngine::release_ball_now() {
    if (scene_.ball && !released_) release();
    copy_state();
}

MujocoIntrospection MujocoEngine::introspect() const {
    const mjModel& m = *model_;
    const mjData& d = *data_;
    MujocoIntrospection out;
    for (int i = 0; i < m.ntendon; ++i) {
        out.tendon_spring_length.push_back(m.tendon_lengthspring[i]);
        out.tendon_stiffness.push_back(m.tendon_stiffness[i]);
        out.tendon_damping.push_back(m.tendon_damping[i]);
    }
    for (int i = 0; i < scene_.total_nodes(); ++i) {
        const int body = 1 + i;
        out.node_joint_count.push_back(m.body_jntnum[body]);
        out.node_contact_solref.push_back(m.geom_solref[mjNREF * m.body_geomadr[body]]);
    }
    out.nconmax = m.nconmax;
    out.njmax = m.njmax;
    out.nstack = m.nstack;
    out.nbuffer = d.nbuffer;
    out.maxuse_stack = d.maxuse_stack;
    out.maxuse_con = d.maxuse_con;
    out.ncon = d.ncon;
    out.solver = m.opt.solver == mjSOL_NEWTON ? "Newton" : m.opt.solver == mjSOL_CG ? "CG" : "PGS";
    out.integrator = m.opt.integrator == mjINT_EULER ? "Euler" : m.opt.integrator == mjINT_RK4 ? "RK4" : "implicit";
    return out;
}

}  // namespace

std::unique_ptr<Engine> make_mujoco_engine(const Scene& scene, const RunSettings& run, const MujocoSettings& settings) {
    return std::make_unique<MujocoEngine>(scene, run, settings);
}

MujocoIntrospection introspect_mujoco_engine(const Engine& engine) {
    const auto* mujoco = dynamic_cast<const MujocoEngine*>(&engine);
    if (!mujoco) throw std::invalid_argument("introspect_mujoco_engine: not a MuJoCo engine");
    return mujoco->introspect();
}

std::string mujoco_version() { return std::string("MuJoCo ") + mj_versionString(); }

}  // namespace tramp
