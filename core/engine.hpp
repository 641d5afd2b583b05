// What the suite sees of any dynamic engine (the hand-written model, Bullet): a case's scene
// stepped by a fixed dt, yielding States. Every metric is computed from those States by the
// suite, so all engines are judged by one definition.
#pragma once

#include "core/observables.hpp"
#include "core/scene.hpp"
#include "core/state.hpp"

#include <cmath>
#include <string>

namespace tramp {

class Engine {
public:
    virtual ~Engine() = default;
    virtual std::string name() const = 0;
    // Advances the state by one time step.
    virtual void step() = 0;
    virtual const State& state() const = 0;
    virtual const Scene& scene() const = 0;
    virtual double dt() const = 0;
    // Sets every velocity (nodes and ball) to zero: kinetic damping for static relaxation. It
    // removes energy without moving any equilibrium.
    virtual void remove_kinetic_energy() = 0;
    // Releases the ball now, whatever the release time (used by static relaxation).
    virtual void release_ball_now() = 0;
    // Nodes within the ball radius at the current state (docs/metrics.md definition).
    virtual ContactCount contacts() const { return count_contacts(scene(), state()); }
    // The instant (s) inside the last step at which the ball's contact (any node within its
    // radius) last began or ended, for an engine that locates it; NaN otherwise, and then the
    // sample's own time stands for it (docs/metrics.md, contact phases).
    virtual double contact_change_time() const { return NAN; }
};

}  // namespace tramp
