// Builds a dynamic engine by name: `model` (model/), `bullet` (reference/: Bullet with the
// penalty ball), `bullet_native` (reference/: Bullet's own contact, a contact-law study),
// `mujoco` (mujoco/), `modal` or `modal_exact` (modal/: a linear net mode by mode). The name is parsed once into its EngineId (core/engine_names.hpp).
#pragma once

#include "core/engine.hpp"

#include <cmath>
#include <memory>
#include <string>

namespace tramp {

// Throws std::invalid_argument for an unknown engine or a scene or dt the engine refuses.
std::unique_ptr<Engine> make_engine(const std::string& engine, const Scene& scene, const RunSettings& run);
bool bullet_available();
bool mujoco_available();
// Why `engine` cannot represent the case, before anything is built: MuJoCo 2.2.2's size limits on
// `scene`, an `integrator` it has no counterpart for (when given), a scene that is no linear net
// without contact over `duration_s` for the modal engines (modal/modal_refusal.hpp; an unbounded
// run when not given), and for every engine an estimate of its memory above what this process may
// have (runs/memory_estimate.hpp); empty when it can.
std::string engine_refusal(const std::string& engine, const Scene& scene, const std::string& integrator = {},
                           double duration_s = INFINITY);

}  // namespace tramp
