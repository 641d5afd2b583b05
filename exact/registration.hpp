// Engine `exact`'s registration row (core/engine_registration.hpp): a static engine, solving each
// equilibrium problem by Newton; its memory is that of the sparse factorisation.
#pragma once

#include "core/engine_registration.hpp"

namespace tramp {

const EngineRegistration& exact_registration();

}  // namespace tramp
