// The independent engine's dynamic stage: its run at two error tolerances a hundredfold apart and
// a third with the ball's start nudged, the finer run's metrics with the larger change as their
// error, and the cost rule that refuses a scene before it runs.
#pragma once

#include "core/engine_registration.hpp"
#include "core/scene.hpp"
#include "independent/event_integration.hpp"

#include <string>

namespace tramp::independent {

// The run whose metrics are reported, and the one a hundredfold looser whose change from it is the
// stated error: Dormand–Prince's global error shrinks like the tolerance to the power 5/5 or less,
// so the looser run's error bounds the finer's by that hundredfold (docs/engines.md, `independent`).
inline constexpr Tolerances kReportedTolerances{1e-12, 1e-12};
inline constexpr Tolerances kErrorTolerances{1e-10, 1e-10};

// A start known to this (m, along x, y and z) must give the same metric: the truth's nudge
// (truth/truth.hpp kNudge), so that the two truths' errors count the path's sensitivity alike.
inline constexpr double kStartNudge = 1e-9;

// The most node-seconds (nodes × simulated seconds) it runs: see cost_refusal.
inline constexpr double kMostNodeSeconds = 3000;

// The metrics of one run at `tolerances`, without errors, and its step count.
struct SingleRun {
    std::vector<NamedValue> metrics;
    IntegrationCount count;
};
SingleRun run_once(const Scene& scene, double duration, Tolerances tolerances);

// The metrics of the finer run, each with its error: the larger of its change from the looser run
// and from a run whose ball starts kStartNudge away (infinite for a metric either lacks).
OwnObservation observe(const Scene& scene, const RunSettings& run);

// Empty when the scene's nodes × `duration_s` is within kMostNodeSeconds, else why not (the
// integrator plays no part: it runs its own step).
std::string cost_refusal(const Scene& scene, const std::string& integrator, double duration_s);

}  // namespace tramp::independent
