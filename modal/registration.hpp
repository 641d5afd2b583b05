// Engines `modal` and `modal_exact`'s registration rows (core/engine_registration.hpp): dynamic,
// refusing a scene the modes do not hold (modal/modal_refusal.hpp), no stability estimate (their
// step is the scheme's exact matrix power: an unstable dt blows up exactly as the scheme does).
#pragma once

#include "core/engine_registration.hpp"

namespace tramp {

const EngineRegistration& modal_registration();
const EngineRegistration& modal_exact_registration();

}  // namespace tramp
