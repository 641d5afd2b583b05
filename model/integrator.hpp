// Time integrators: each sees only a State and a force evaluation (ForceModel), and states its
// order and its stability limit on an undamped oscillation (ω·dt below the limit).
#pragma once

#include "model/forces.hpp"
#include "core/state.hpp"

#include <memory>
#include <string>
#include <vector>

namespace tramp {

class Integrator {
public:
    virtual ~Integrator() = default;
    virtual std::string name() const = 0;
    virtual int order() const = 0;
    // Largest ω_max·dt that is stable for an undamped linear oscillator.
    virtual double stability_limit() const = 0;
    // Advances `state` by dt. The ball moves with `ball_inverse_mass` (0 while it is held).
    virtual void step(const ForceModel& model, double ball_inverse_mass, State& state, double dt) = 0;
    // The state was changed from outside (velocities zeroed, ball released): drop cached forces.
    virtual void reset() {}
    // Largest stable dt for this scene by the Gershgorin estimate (model/stability.hpp). Schemes
    // that treat a term implicitly or subcycle it leave that term out.
    virtual double dt_limit(const Scene& scene) const;
};

// Throws std::invalid_argument for an unknown name, listing the known ones.
std::unique_ptr<Integrator> make_integrator(const std::string& name);
std::vector<std::string> integrator_names();

}  // namespace tramp
