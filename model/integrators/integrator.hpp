// Time integrators: each sees only a State and a force evaluation (ForceModel), and states its
// order and its stability condition on a damped mode x'' + 2γ·x' + ω²·x = 0, derived from its
// amplification matrix (model/integrators/stability.hpp explains why that condition on the box of modes the
// scene's Gershgorin bounds allow makes the whole scene stable).
#pragma once

#include "core/integrator_names.hpp"
#include "core/state.hpp"
#include "model/forces.hpp"
#include "model/integrators/stability.hpp"

#include <Eigen/Core>

#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace tramp {

class Integrator {
public:
    virtual ~Integrator() = default;
    virtual std::string name() const = 0;
    virtual int order() const = 0;
    // Advances `state` by dt. The ball moves with `ball_inverse_mass` (0 while it is held).
    virtual void step(const ForceModel& model, double ball_inverse_mass, State& state, double dt) = 0;
    // The state was changed from outside (velocities zeroed, ball released): drop cached forces.
    virtual void reset() {}
    // The instant (s) inside the last step at which the ball's contact (any node within its
    // radius) last began or ended, when the scheme located it; NaN otherwise (the sample's time
    // then stands for it, docs/metrics.md).
    virtual double contact_change_time() const { return NAN; }
    // Whether its step follows an error estimate (docs/integrators.md): dt is then the sampling
    // interval, which no stability condition limits.
    virtual bool error_controlled() const { return false; }
    // The steps and force evaluations it took, when it chooses them itself.
    virtual std::optional<IntegratorWork> work() const { return std::nullopt; }

    // One step of the scheme on one damped mode, as the matrix taking (x, v) to the next (x, v): the
    // amplification matrix its stability condition comes from.
    virtual Eigen::Matrix2d amplification(const DampedMode& mode, double dt) const = 0;
    // Largest dt for which every mode within the bounds is stable: the header's condition at the
    // worst mode of the box [0, Ω²] × [0, Γ].
    virtual double stable_dt(const ModeBounds& bounds) const = 0;
    // stable_dt of the scene's bounds for a run of `duration` s: the largest dt the model accepts.
    double dt_limit(const Scene& scene, double duration = kUnlimitedDuration) const;
};

// require_stable_dt of run.dt, for a scheme stepping at dt; an error-controlled one caps its own
// step, so dt (a sampling interval) is refused only when no step is stable (its estimate is 0).
void require_stable_step(const Scene& scene, const RunSettings& run, const Integrator& integrator);

// Smallest dt at which one mode's amplification matrix has a spectral radius above 1 (a geometric
// scan up to dt_max, then bisection to 1e-9 relative); dt_max when none is found below it.
double first_unstable_dt(const Integrator& integrator, const DampedMode& mode, double dt_max);

// One of core's integrator names (core/integrator_names.hpp), an error-controlled one at
// `tolerance`; throws std::invalid_argument for an unknown name, listing the known ones.
std::unique_ptr<Integrator> make_integrator(const std::string& name, double tolerance = kDefaultTolerance);

}  // namespace tramp
