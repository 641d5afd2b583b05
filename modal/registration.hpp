// The registration rows (core/engine_registration.hpp) of the exact-solution engines: `modal` (the
// case's scheme mode by mode through its one-step matrix) and `modal_exact` (the exact motion).
#pragma once

#include "core/engine_registration.hpp"

namespace tramp {

const EngineRegistration& modal_registration();
const EngineRegistration& modal_exact_registration();

}  // namespace tramp
