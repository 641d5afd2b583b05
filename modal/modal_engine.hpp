// Engines `modal` and `modal_exact` (docs/engines.md): a linear net (rest length 0, no dashpots,
// no contact) predicted mode by mode from the eigendecomposition of its link Laplacian
// (modal/net_modes.hpp), on core/ and Eigen alone, so they judge the model with none of its code.
// - `modal_exact`: the exact motion, each mode's cosine and sine at its own ω about the static
//   sag, evaluated at each sample's instant k·dt (no time step, no integration error).
// - `modal`: the case's integrator, each mode through that scheme's one-step matrix
//   (modal/step_map.hpp): the scheme's discrete trajectory, exact to round-off.
// A ball that never comes within reach flies under gravity alone (the same one-step map at ω = 0
// for `modal`; the parabola for `modal_exact`). Both throw std::invalid_argument with
// modal/modal_refusal.hpp's line for a scene they cannot predict.
#pragma once

#include "core/engine.hpp"

#include <memory>

namespace tramp {

std::unique_ptr<Engine> make_modal_engine(const Scene& scene, const RunSettings& run);
std::unique_ptr<Engine> make_modal_exact_engine(const Scene& scene, const RunSettings& run);

}  // namespace tramp
