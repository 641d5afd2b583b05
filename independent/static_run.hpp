// The independent engine's static stages (docs/metrics.md, "Static metrics"; docs/engines.md,
// `independent`): each problem relaxed by independent/static_relaxation.hpp to two residual
// targets a hundredfold apart, the finer state's metrics reported with their change from the
// looser one as their error, and the cost rule that refuses a stage before it runs.
#pragma once

#include "core/engine_registration.hpp"
#include "core/scene.hpp"
#include "independent/static_relaxation.hpp"

#include <string>

namespace tramp::independent {

// The residual targets, as fractions of the force scale (static_relaxation.hpp): the reported
// state, and the one whose change from it is the stated error. The residual falls as the
// displacement from the equilibrium does (linearly, near it), so the looser state is about a
// hundred times farther from the equilibrium than the reported one and the change bounds the
// reported state's distance with that margin.
inline constexpr double kReportedResidual = 1e-12;
inline constexpr double kErrorResidual = 1e-10;

// The residual targets of `plan`, as fractions of its force scale: kReportedResidual, or its
// round-off floor where that is higher (a stiff contact), and a hundred times that for the error;
// the looser never below kErrorResidual. The hundredfold ratio keeps the change an honest bound:
// with the residual falling as the distance, the reported state's distance is about 1/99 of it.
struct ResidualTargets {
    double error, reported;
};
ResidualTargets residual_targets(const RelaxationPlan& plan);

// The most node-steps (nodes × steps of its plan's budget) a static stage is allowed: see
// static_cost_refusal.
inline constexpr double kMostStaticNodeSteps = 2e8;

// `stage` (Stage::rest or Stage::loaded) of `scene`: its metrics with errors, or a note, or a failure.
OwnStaticStage observe_static(const Scene& scene, Stage stage);

// Empty when the stage's planned budget (nodes × tried steps) is within kMostStaticNodeSteps, or
// when the stage has no problem (observe_static notes why), else why it is refused.
std::string static_cost_refusal(const Scene& scene, Stage stage);

}  // namespace tramp::independent
