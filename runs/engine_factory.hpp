// The engines' registration rows (core/engine_registration.hpp), gathered from their folders: the
// one place that builds an engine by name, or asks an engine's folder anything (its refusals, its
// memory, its stability estimate, its substeps, its code paths, its version). Every other folder
// of the suite sees engines through these functions and core's `Engine` interface, and includes
// no engine's code. The name is parsed once into its EngineId (core/engine_names.hpp).
#pragma once

#include "core/engine.hpp"
#include "core/engine_registration.hpp"

#include <cmath>
#include <memory>
#include <string>

namespace tramp {

// The row of engine `id`, or null when the engine is not built (TRAMP_WITH_BULLET=OFF,
// TRAMP_WITH_MUJOCO=OFF).
const EngineRegistration* registration_of(EngineId id);

// The row of engine `engine`; throws std::invalid_argument for a name that is no engine or an
// engine that is not built.
const EngineRegistration& registration(const std::string& engine);

// Throws std::invalid_argument for an unknown engine, a static one, or a scene or dt the engine
// refuses (StabilityRefusal for a dt above its stability estimate).
std::unique_ptr<Engine> make_engine(const std::string& engine, const Scene& scene, const RunSettings& run);
bool bullet_available();
bool mujoco_available();
// Why `engine` cannot represent the case, before anything is built: its own refusal (MuJoCo 2.2.2's
// size limits on `scene`, an `integrator` it has no counterpart for, when given; for the modal
// engines a scene that is no linear net without contact over `duration_s`, unbounded when not
// given), and for every engine an estimate of its memory above what this process may have
// (runs/memory_estimate.hpp); empty when it can.
std::string engine_refusal(const std::string& engine, const Scene& scene, const std::string& integrator = {},
                           double duration_s = INFINITY);

// The largest dt engine `id`'s stability estimate accepts for `integrator` on `scene` over a run of
// `duration` s (infinity for an engine without one).
double stable_dt(EngineId id, const Scene& scene, const std::string& integrator, double duration = INFINITY);

}  // namespace tramp
