// Which of engine `model`'s code paths a case takes, by the model's own rules
// (its registration row, model/registration.cpp), so that whoever asks — the coverage of the
// scene features (validation/coverage_features.hpp) — never copies a threshold.
#pragma once

#include "core/scene.hpp"

namespace tramp {

// Whether the model steps the case by the row sweep, its fast path for big nets: the integrator
// is symplectic_euler and the scene has enough nodes for its automatic passes to sweep rows.
bool model_sweeps_rows(const Scene& scene, const RunSettings& run);

// The most threads the model gives one of the scene's nets: run.threads for a net large enough
// to be split between threads, 1 when every net is below that size.
int model_net_threads(const Scene& scene, const RunSettings& run);

}  // namespace tramp
