// Engine `model`: the hand-written spring–dashpot net and penalty ball, stepped by a named
// integrator. Refuses an unstable dt before it starts and stops a run that goes non-finite or
// gains energy without bound, naming the time, the node and the likely cause.
#pragma once

#include "core/engine.hpp"
#include "model/forces.hpp"
#include "model/integrator.hpp"

#include <memory>
#include <stdexcept>

namespace tramp {

class SimulationError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class ModelEngine final : public Engine {
public:
    // Throws std::invalid_argument for a bad scene, an unknown integrator or an unstable dt.
    ModelEngine(const Scene& scene, const RunSettings& run);

    std::string name() const override { return "model"; }
    void step() override;
    const State& state() const override { return state_; }
    const Scene& scene() const override { return model_.scene(); }
    double dt() const override { return dt_; }
    void remove_kinetic_energy() override;
    void release_ball_now() override;
    // The same nodes as count_contacts, found through the contact term's search window.
    ContactCount contacts() const override;

    long steps() const { return steps_; }
    const Integrator& integrator() const { return *integrator_; }
    const ForceModel& force_model() const { return model_; }

private:
    bool ball_free_at(double time) const;
    void guard_against_blow_up();

    ForceModel model_;
    std::unique_ptr<Integrator> integrator_;
    State state_;
    double dt_;
    long steps_ = 0;
    bool released_ = false;
    double initial_energy_ = 0;
};

}  // namespace tramp
