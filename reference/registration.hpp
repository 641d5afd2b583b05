// The registration rows (core/engine_registration.hpp) of the Bullet engines: `bullet` (Bullet with
// the penalty ball) and `bullet_native` (Bullet's own constraint contact, a contact-law study).
#pragma once

#include "core/engine_registration.hpp"

namespace tramp {

const EngineRegistration& bullet_registration();
const EngineRegistration& bullet_native_registration();

}  // namespace tramp
