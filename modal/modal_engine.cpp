#include "modal/modal_engine.hpp"

#include "core/release.hpp"
#include "modal/modal_net.hpp"
#include "modal/modal_refusal.hpp"
#include "modal/step_map.hpp"

#include <cmath>
#include <stdexcept>

namespace tramp {

namespace {

// What both engines share: the scene, the sampled state, and the nets in modal coordinates.
class ModalBase : public Engine {
public:
    ModalBase(const Scene& scene, const RunSettings& run, bool stepping)
        : scene_(scene), state_(initial_state(scene)), dt_(run.dt) {
        if (!(dt_ > 0) || !std::isfinite(dt_)) throw std::invalid_argument("dt must be > 0");
        validate_scene(scene_);
        if (const std::string why = modal_refusal(scene_, run.duration, run.integrator, stepping); !why.empty())
            throw std::invalid_argument(why);
        nets_ = modal_coordinates(scene_, state_);
    }
    const State& state() const override { return state_; }
    const Scene& scene() const override { return scene_; }
    double dt() const override { return dt_; }

protected:
    // The next sample's instant, k·dt as the model counts it.
    double advance_clock() { return static_cast<double>(++steps_) * dt_; }
    Vec3 gravity() const { return Vec3(0, 0, -scene_.gravity); }

    Scene scene_;
    State state_;
    double dt_;
    long steps_ = 0;
    std::vector<ModalCoordinates> nets_;
};

// `modal`: each mode, and the free ball, through the scheme's one-step map.
class SteppedModes final : public ModalBase {
public:
    SteppedModes(const Scene& scene, const RunSettings& run) : ModalBase(scene, run, true) {
        const ModalScheme scheme = modal_scheme(run.integrator)->scheme;
        for (const ModalCoordinates& c : nets_) {
            Eigen::Matrix<double, Eigen::Dynamic, 4> maps(c.modes.omega2.size(), 4);
            for (Eigen::Index i = 0; i < maps.rows(); ++i) {
                const Eigen::Matrix2d a = one_step(scheme, c.modes.omega2[i], 0.0, dt_).A;
                maps.row(i) << a(0, 0), a(0, 1), a(1, 0), a(1, 1);
            }
            maps_.push_back(maps);
        }
        for (int axis = 0; axis < 3; ++axis) ball_steps_[axis] = one_step(scheme, 0.0, gravity()[axis], dt_);
    }
    const EngineTraits& traits() const override { return engine_traits(EngineId::modal); }

    void step() override {
        if (scene_.ball && !released_ && ball_free_for_step(state_.time, scene_.ball->release_time, dt_))
            release_ball_now();
        for (std::size_t n = 0; n < nets_.size(); ++n) {
            ModalCoordinates& c = nets_[n];
            const auto& m = maps_[n];
            const Eigen::MatrixXd q = c.q;
            c.q = (q.array().colwise() * m.col(0).array() + c.rate.array().colwise() * m.col(1).array()).matrix();
            c.rate = (q.array().colwise() * m.col(2).array() + c.rate.array().colwise() * m.col(3).array()).matrix();
        }
        if (released_)
            for (int axis = 0; axis < 3; ++axis) {
                const Eigen::Vector2d next =
                    ball_steps_[axis].A * Eigen::Vector2d(state_.ball_position[axis], state_.ball_velocity[axis]) +
                    ball_steps_[axis].b;
                state_.ball_position[axis] = next[0];
                state_.ball_velocity[axis] = next[1];
            }
        state_.time = advance_clock();
        write_nodes(nets_, state_);
    }
    void remove_kinetic_energy() override {
        for (ModalCoordinates& c : nets_) c.rate.setZero();
        state_.ball_velocity.setZero();
        write_nodes(nets_, state_);
    }
    void release_ball_now() override {
        if (!scene_.ball || released_) return;
        released_ = true;
        state_.ball_velocity = scene_.ball->velocity;
    }

private:
    std::vector<Eigen::Matrix<double, Eigen::Dynamic, 4>> maps_;  // per mode: A₀₀, A₀₁, A₁₀, A₁₁
    AffineStep ball_steps_[3];  // the free ball's map per axis (ω = 0, gravity along −z)
    bool released_ = false;
};

// `modal_exact`: each mode's cosine and sine about the sag from the last base instant, the ball's
// parabola from its launch; no time step.
class ExactModes final : public ModalBase {
public:
    ExactModes(const Scene& scene, const RunSettings& run) : ModalBase(scene, run, false) {
        rebase(0.0);
        if (scene_.ball) {
            launch_time_ = scene_.ball->release_time;
            launch_velocity_ = scene_.ball->velocity;
        }
        ball_start_ = state_.ball_position;
    }
    const EngineTraits& traits() const override { return engine_traits(EngineId::modal_exact); }

    void step() override {
        state_.time = advance_clock();
        evaluate(state_.time);
    }
    void remove_kinetic_energy() override {
        for (ModalCoordinates& c : nets_) c.rate.setZero();
        rebase(state_.time);
        if (scene_.ball && state_.time >= launch_time_) {
            ball_start_ = state_.ball_position;
            launch_velocity_.setZero();
            launch_time_ = state_.time;
        }
        state_.ball_velocity.setZero();
        write_nodes(nets_, state_);
    }
    void release_ball_now() override {
        if (!scene_.ball || state_.time >= launch_time_) return;
        launch_time_ = state_.time;
    }

private:
    void rebase(double time) {
        base_time_ = time;
        base_q_.clear();
        base_rate_.clear();
        for (const ModalCoordinates& c : nets_) {
            base_q_.push_back(c.q);
            base_rate_.push_back(c.rate);
        }
    }
    void evaluate(double time) {
        const double tau = time - base_time_;
        for (std::size_t n = 0; n < nets_.size(); ++n) {
            ModalCoordinates& c = nets_[n];
            const Eigen::ArrayXd omega = c.modes.omega2.array().sqrt();
            const Eigen::ArrayXd cosine = (omega * tau).cos(), sine = (omega * tau).sin();
            c.q = (base_q_[n].array().colwise() * cosine + base_rate_[n].array().colwise() * (sine / omega)).matrix();
            c.rate =
                (base_rate_[n].array().colwise() * cosine - base_q_[n].array().colwise() * (omega * sine)).matrix();
        }
        write_nodes(nets_, state_);
        if (!scene_.ball || time < launch_time_) return;
        const double flight = time - launch_time_;
        state_.ball_position = ball_start_ + flight * launch_velocity_ + 0.5 * flight * flight * gravity();
        state_.ball_velocity = launch_velocity_ + flight * gravity();
    }

    double base_time_ = 0;
    std::vector<Eigen::MatrixXd> base_q_, base_rate_;
    double launch_time_ = INFINITY;  // s: when the ball leaves ball_start_ at launch_velocity_
    Vec3 ball_start_ = Vec3::Zero(), launch_velocity_ = Vec3::Zero();
};

}  // namespace

std::unique_ptr<Engine> make_modal_engine(const Scene& scene, const RunSettings& run) {
    return std::make_unique<SteppedModes>(scene, run);
}

std::unique_ptr<Engine> make_modal_exact_engine(const Scene& scene, const RunSettings& run) {
    return std::make_unique<ExactModes>(scene, run);
}

}  // namespace tramp
