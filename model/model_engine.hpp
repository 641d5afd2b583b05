// Engine `model`: the hand-written spring–dashpot net and penalty ball, stepped by a named
// integrator. Refuses an unstable dt before it starts (StabilityRefusal) and stops a run that goes
// non-finite or gains energy without bound (SimulationError), naming the time, the free node that
// diverged first and the likely cause.
#pragma once

#include "core/engine.hpp"
#include "core/engine_errors.hpp"
#include "model/forces.hpp"
#include "model/integrators/integrator.hpp"

#include <memory>
#include <stdexcept>

namespace tramp {

class ModelEngine final : public Engine {
public:
    // Throws std::invalid_argument for a bad scene or an unknown integrator, StabilityRefusal (an
    // invalid_argument) for a dt above the estimate of a run of run.duration seconds.
    ModelEngine(const Scene& scene, const RunSettings& run);

    const EngineTraits& traits() const override { return engine_traits(EngineId::model); }
    void step() override;
    // With symplectic_euler and no release inside the span: SymplecticEuler::advance (two steps
    // per pass where the row sweep runs), blow-ups checked once at the end; else step by step.
    void advance(long steps) override;
    const State& state() const override { return state_; }
    const Scene& scene() const override { return model_.scene(); }
    double dt() const override { return dt_; }
    void remove_kinetic_energy() override;
    void release_ball_now() override;
    // The same nodes as count_contacts, found through the contact term's search window.
    ContactCount contacts() const override;
    double contact_change_time() const override { return integrator_->contact_change_time(); }
    std::optional<IntegratorWork> work() const override { return integrator_->work(); }

    long steps() const { return steps_; }
    const Integrator& integrator() const { return *integrator_; }
    const ForceModel& force_model() const { return model_; }

private:
    bool ball_free_at(double time) const;
    void guard_against_blow_up();
    [[noreturn]] void fail(const std::string& what) const;
    // "node 24 of trampoline 0 (ix 3, iy 3)".
    std::string describe_node(int index) const;

    ForceModel model_;
    std::unique_ptr<Integrator> integrator_;
    State state_;
    double dt_;
    long steps_ = 0;
    bool released_ = false;
    double duration_;
    double initial_energy_ = 0;
    // The fastest free node at the last energy check: where a blow-up that goes non-finite before
    // the next check started (every node is non-finite a few steps after the first).
    int fastest_free_ = -1;
    double fastest_speed_ = 0, fastest_time_ = 0;
};

}  // namespace tramp
