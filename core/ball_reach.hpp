// Whether a ball can come within reach of a net during a run (docs/integrators.md, stability
// estimate): the one rule the model's stability estimate and the modal engines' refusal
// (modal/modal_scene.hpp) both ask, so "the ball never touches the net" means the same everywhere.
#pragma once

#include "core/scene.hpp"

namespace tramp {

// Whether the ball can come within its radius of a node of any trampoline during [0, duration]:
// until its first contact it moves under gravity alone (held at its start before release_time), and
// every node stays within node_excursion_bound of its flat plate. Sampled along the path with a
// margin of the distance travelled between samples, so it errs only towards "can reach".
bool ball_can_reach_a_net(const Scene& scene, double duration);

// A bound (m) on how far any node of this net moves from its flat position while nothing but
// gravity and its own links act on it: energy never rises, ½(1 − ε)·λmin·|u|² − Q(ε) ≤ ½kΣ(L − L0)²
// − its flat value, and the weight releases at most m·g·√N·|u|; λmin = 8k·sin²(π/(2(n − 1))) is the
// smallest eigenvalue of the free nodes' link Laplacian and Q(ε) = ½k·links·(√ε·s − L0/√ε)² (zero for
// rest length 0). Doubled against the schemes' energy wobble. Infinite for a net without stiffness.
double node_excursion_bound(const TrampolineSpec& t, double gravity);

// Distance (m) from a world point to the flat plate of `t` (the square of its nodes at t = 0).
double distance_to_plate(const TrampolineSpec& t, const Vec3& point);

}  // namespace tramp
