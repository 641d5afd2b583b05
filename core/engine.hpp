// What the suite sees of any dynamic engine (the hand-written model, Bullet, MuJoCo): a case's
// scene stepped by a fixed dt, yielding States. Every metric is computed from those States by the
// suite, so all engines are judged by one definition. Each engine states its traits (what it is,
// the integrators it offers, what it refuses, whether it locates contact changes) as its row of
// core/engine_names.hpp's table, so a decision taken before it is built reads the same row.
#pragma once

#include "core/engine_names.hpp"
#include "core/observables.hpp"
#include "core/scene.hpp"
#include "core/state.hpp"

#include <cmath>
#include <optional>
#include <string>

namespace tramp {

class Engine {
public:
    virtual ~Engine() = default;
    virtual const EngineTraits& traits() const = 0;
    std::string name() const { return std::string(traits().name); }
    // Advances the state by one time step.
    virtual void step() = 0;
    // Advances by `steps` steps with nothing observed between them (a speed benchmark): an engine
    // may fuse them, to the same bits (the model's row sweep runs two steps per pass over a big
    // net). The default steps one at a time.
    virtual void advance(long steps) {
        for (long k = 0; k < steps; ++k) step();
    }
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
    // The steps and force evaluations taken, for an engine whose step follows an error estimate
    // rather than dt; nothing otherwise.
    virtual std::optional<IntegratorWork> work() const { return std::nullopt; }
};

}  // namespace tramp
