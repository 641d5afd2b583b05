#include "model/model_engine.hpp"

#include "core/release.hpp"

#include "core/observables.hpp"
#include "model/stability.hpp"

#include <cmath>
#include <sstream>

namespace tramp {

namespace {
// Checking every node each step would cost a full pass; a blow-up grows by orders of magnitude
// within a few steps, so looking every 16 steps (energy every 256) still stops it early.
constexpr long kFiniteCheckInterval = 16;
constexpr long kEnergyCheckInterval = 256;
// An energy gain of this many times the energy scale is runaway, not dynamics.
constexpr double kRunawayFactor = 100.0;
}  // namespace

ModelEngine::ModelEngine(const Scene& scene, const RunSettings& run)
    : model_(scene, run.threads), integrator_(make_integrator(run.integrator)), state_(initial_state(scene)), dt_(run.dt) {
    if (!(dt_ > 0) || !std::isfinite(dt_)) throw std::invalid_argument("dt must be > 0");
    if (run.enforce_stability_estimate) require_stable_dt(scene, dt_, *integrator_);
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

void ModelEngine::guard_against_blow_up() {
    auto fail = [&](const std::string& what) {
        const StabilityEstimate estimate = estimate_stability(scene());
        std::ostringstream message;
        message << "at t = " << state_.time << " s " << what << "; likely cause: dt = " << dt_
                << " s is too large for the stiffest term (estimate " << integrator_->dt_limit(scene())
                << " s from " << estimate.stiffest << ") or a contact deeper than the penalty can resolve";
        throw SimulationError(message.str());
    };
    if (!state_.ball_position.allFinite() || !state_.ball_velocity.allFinite()) fail("the ball has a non-finite state");
    if (steps_ % kFiniteCheckInterval == 0) {
        const auto& p = state_.position;
        if (!p.all_finite()) {
            for (int i = 0; i < p.size(); ++i)
                if (!p.at(i).allFinite()) fail(scene().describe_node(i) + " has a non-finite position");
        }
    }
    if (steps_ % kEnergyCheckInterval == 0) {
        const double now = energy(scene(), state_).total();
        if (now - initial_energy_ > kRunawayFactor * (std::abs(initial_energy_) + 1.0)) {
            const auto& v = state_.velocity;
            int fastest = 0;
            double speed2 = -1;
            for (int i = 0; i < v.size(); ++i)
                if (v.at(i).squaredNorm() > speed2) { speed2 = v.at(i).squaredNorm(); fastest = i; }
            std::ostringstream what;
            what << "the energy ran away (" << now << " J from " << initial_energy_ << " J), fastest "
                 << scene().describe_node(fastest)
                 << " at " << std::sqrt(speed2) << " m/s";
            fail(what.str());
        }
    }
}

}  // namespace tramp
