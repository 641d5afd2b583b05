// Engine `mujoco`'s registration row (core/engine_registration.hpp): MuJoCo 2.2.2, which refuses a
// scene beyond its size limits and an integrator it has no counterpart for.
#pragma once

#include "core/engine_registration.hpp"

namespace tramp {

const EngineRegistration& mujoco_registration();

}  // namespace tramp
