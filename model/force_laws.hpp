// The two force laws of the model (docs/physics.md), as pure functions of the geometry they act
// on: no state, no scene, no loop. Every term and kernel of model/ that applies a law calls these,
// so each law is written once. (The judging engines in reference/ and mujoco/ write the laws in
// their own code on purpose: a bug here must not hide in them too.)
#pragma once

#include "core/scene.hpp"

#include <algorithm>
#include <cmath>

namespace tramp {

// Link law T = k·(L − L0) + c·dL/dt along the link, as T/L for d = X_b − X_a and ḋ = U_b − U_a:
// T/L = k·(1 − L0/L) + c·(d·ḋ)/L², so that (T/L)·d is the force (N) on the first end. With
// L0 = 0 no square root is needed.
template <bool ZeroRestLength>
inline double tension_per_length(double dx, double dy, double dz, double du, double dv, double dw, double k, double c,
                                 double rest_length) {
    const double length2 = dx * dx + dy * dy + dz * dz;
    const double stretch_rate = dx * du + dy * dv + dz * dw;  // L·dL/dt
    if constexpr (ZeroRestLength) {
        // Coincident ends have no direction; the floor keeps 1/L² finite there, where d = 0
        // makes the force 0 anyway. A max, not a branch, so the loops vectorise.
        const double inv_length2 = 1.0 / std::max(length2, 1e-300);
        return k + c * stretch_rate * inv_length2;
    } else {
        // Floored likewise: finite for any rest length below 1e150 m.
        const double inv_length = 1.0 / std::max(std::sqrt(length2), 1e-150);
        return k * (1.0 - rest_length * inv_length) + c * stretch_rate * inv_length * inv_length;
    }
}

// Penalty contact law: a node at d = X − C from the ball centre, |d| = distance ≤ radius, is
// pushed by k_c·(r − |d|)·d/|d| (N); the ball takes the opposite force. The caller has made the
// contact test (|d| ≤ r) and excluded distance = 0, where the push has no direction.
inline Vec3 penalty_push(const Vec3& d, double distance, double radius, double contact_stiffness) {
    return contact_stiffness * (radius - distance) / distance * d;
}

}  // namespace tramp
