#include "model/model_engine.hpp"

#include "core/observables.hpp"
#include "core/release.hpp"
#include "model/integrators/stability.hpp"
#include "model/integrators/symplectic_euler.hpp"

#include <cmath>
#include <sstream>

namespace tramp {

namespace {
// Checking every node each step would cost a full pass; a blow-up grows by orders of magnitude
// within a few steps, so looking every 16 steps (energy every 256) still stops it early.
constexpr long kFiniteCheckInterval = 16;
constexpr long kEnergyCheckInterval = 256;
}  // namespace

ModelEngine::ModelEngine(const Scene& scene, const RunSettings& run)
    : model_(scene, run.threads),
      integrator_(make_integrator(run.integrator, run.tolerance)),
      state_(initial_state(scene)),
      dt_(run.dt),
      duration_(run.duration) {
    if (!(dt_ > 0) || !std::isfinite(dt_)) throw std::invalid_argument("dt must be > 0");
    if (run.enforce_stability_estimate) require_stable_step(scene, run, *integrator_);
    initial_energy_ = energy(scene, state_).total();
}

bool ModelEngine::ball_free_at(double time) const {
    return scene().ball && ball_free_for_step(time, scene().ball->release_time, dt_);
}

void ModelEngine::release_ball_now() {
    if (!scene().ball || released_) return;
    released_ = true;
    state_.ball_velocity = scene().ball->velocity;
    integrator_->reset();
}

void ModelEngine::step() {
    if (!released_ && ball_free_at(state_.time)) release_ball_now();
    integrator_->step(model_, released_ ? model_.ball_inverse_mass() : 0.0, state_, dt_);
    ++steps_;
    state_.time = static_cast<double>(steps_) * dt_;
    guard_against_blow_up();
}

void ModelEngine::advance(long steps) {
    auto* sweep = dynamic_cast<SymplecticEuler*>(integrator_.get());
    const bool releases_inside =
        scene().ball && !released_ && ball_free_at(state_.time + static_cast<double>(steps) * dt_);
    if (!sweep || releases_inside || steps <= 0) return Engine::advance(steps);
    sweep->advance(model_, released_ ? model_.ball_inverse_mass() : 0.0, state_, dt_, steps);
    steps_ += steps;
    state_.time = static_cast<double>(steps_) * dt_;
    if (!(state_.position.all_finite() && state_.velocity.all_finite() && state_.ball_position.allFinite()))
        fail("the state went non-finite during an unobserved advance");
}

ContactCount ModelEngine::contacts() const {
    Forces found;
    model_.count_contacts(state_, found);
    return {found.contact_nodes, found.first_trampoline};
}

void ModelEngine::remove_kinetic_energy() {
    state_.velocity.set_zero();
    state_.ball_velocity.setZero();
    integrator_->reset();
}

std::string ModelEngine::describe_node(int index) const {
    const Scene& s = scene();
    int t = 0;
    while (t + 1 < static_cast<int>(s.trampolines.size()) && index >= s.node_offset(t + 1)) ++t;
    const int local = index - s.node_offset(t), n = s.trampolines[t].n;
    return s.describe_node(index) + " (ix " + std::to_string(local % n) + ", iy " + std::to_string(local / n) + ")";
}

void ModelEngine::fail(const std::string& what) const {
    const ModeBounds bounds = mode_bounds(scene(), duration_);
    std::ostringstream message;
    message << "at t = " << state_.time << " s " << what << "; likely cause: dt = " << dt_
            << " s is too large for the stiffest term (estimate " << integrator_->stable_dt(bounds) << " s, "
            << bounds.describe() << ") or a contact deeper than the penalty can resolve";
    throw SimulationError(message.str(), state_.time);
}

void ModelEngine::guard_against_blow_up() {
    if (!state_.ball_position.allFinite() || !state_.ball_velocity.allFinite()) fail("the ball has a non-finite state");
    const Eigen::ArrayXd& inverse_mass = model_.inverse_mass();
    if (steps_ % kFiniteCheckInterval == 0 && !(state_.position.all_finite() && state_.velocity.all_finite())) {
        // Fixed nodes go non-finite too (their inverse mass 0 times an infinite force), so only a
        // free node is named: the fastest at the last check, else the first non-finite one now.
        std::ostringstream what;
        if (fastest_free_ >= 0) {
            what << describe_node(fastest_free_) << " diverged first (" << fastest_speed_
                 << " m/s at t = " << fastest_time_ << " s, the fastest node then); the net is non-finite now";
        } else {
            int first = -1;
            for (int i = 0; i < state_.position.size() && first < 0; ++i)
                if (inverse_mass[i] > 0 && !(state_.position.at(i).allFinite() && state_.velocity.at(i).allFinite()))
                    first = i;
            what << (first >= 0 ? describe_node(first) : std::string("a node")) << " has a non-finite position";
        }
        fail(what.str());
    }
    if (steps_ % kEnergyCheckInterval == 0) {
        const auto& v = state_.velocity;
        Eigen::Index fastest = 0;
        const double speed2 = (v.x.square() + v.y.square() + v.z.square()).maxCoeff(&fastest);
        if (speed2 > 0 && inverse_mass[fastest] > 0) {  // fixed nodes never move
            fastest_free_ = static_cast<int>(fastest);
            fastest_speed_ = std::sqrt(speed2);
            fastest_time_ = state_.time;
        }
        const double now = energy(scene(), state_).total();
        if (energy_ran_away(initial_energy_, now)) {
            std::ostringstream what;
            what << "the energy ran away (" << now << " J from " << initial_energy_ << " J), fastest "
                 << (fastest_free_ >= 0 ? describe_node(fastest_free_) : std::string("node unknown")) << " at "
                 << fastest_speed_ << " m/s";
            fail(what.str());
        }
    }
}

}  // namespace tramp
