// Engine `independent`'s row of the engine table (core/engine_registration.hpp).
#pragma once

#include "core/engine_registration.hpp"

namespace tramp {

const EngineRegistration& independent_registration();

}  // namespace tramp
