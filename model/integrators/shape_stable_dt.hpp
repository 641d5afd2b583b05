// shape_stable_dt — an explicit method's largest stable step on a scene's box of modes, from a
// memo keyed by the box's shape alone, so an engine built again on the same kind of scene (a
// sweep's repeats, a relaxation's dt ladder) does not bisect again.
//
// On the box [0, Ω²] × [0, Γ] the roots S (polynomial_stability.hpp) are Ω times those of the box
// [0, 1] × [0, q], q = Γ/Ω, so the largest stable step is g(q)/Ω. S grows with q, so g falls as q
// grows: g at q rounded up onto a grid 1% apart is at most the true g(q) and within ~1% of it
// (the step is never past the method's bound, and at most ~1% short of it).
#pragma once

#include "model/integrators/integrator.hpp"
#include "model/integrators/stability.hpp"

namespace tramp {

// `method.stable_dt(bounds)`, at most ~1% short of it and never past it; each (method, grid point)
// bisected once per process (a few ms), then read from the memo (thread-safe).
double shape_stable_dt(const Integrator& method, const ModeBounds& bounds);

}  // namespace tramp
