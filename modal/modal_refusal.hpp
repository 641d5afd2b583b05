// Which scenes the modal engines predict (docs/engines.md, `modal` and `modal_exact`): every net
// linear (rest_length 0, damping 0), no larger than the dense eigensolver's size rule
// (modal/net_modes.hpp), and no ball within reach of a node over the run (core/ball_reach.hpp, the
// rule the model's stability estimate asks too). Anything else is refused before the engine is built.
#pragma once

#include "core/scene.hpp"

#include <string>

namespace tramp {

// One line naming the column or the contact that rules `scene` run for `duration_s` out, or empty
// when the modal solution holds.
std::string modal_scene_refusal(const Scene& scene, double duration_s);

// The same, and for engine `modal` (stepping = true) an `integrator` it has no one-step map for.
std::string modal_refusal(const Scene& scene, double duration_s, const std::string& integrator, bool stepping);

}  // namespace tramp
