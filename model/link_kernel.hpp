// The spring–dashpot force of a run of consecutive links, in one contiguous loop over the node
// arrays (vectorises): shared by LinkTerm's whole-net pass and the row sweep (row_sweep.hpp).
#pragma once

#include "core/state.hpp"

#include <algorithm>
#include <cmath>

namespace tramp {

// T/L for one link with d = X_b − X_a and ḋ = U_b − U_a: T/L = k·(1 − L0/L) + c·(d·ḋ)/L², so
// that (T/L)·d is the force on the first end; with L0 = 0 no square root is needed.
template <bool ZeroRestLength>
inline double tension_per_length(double dx, double dy, double dz, double du, double dv, double dw, double k, double c,
                                 double rest_length) {
    const double length2 = dx * dx + dy * dy + dz * dz;
    const double stretch_rate = dx * du + dy * dv + dz * dw;   // L·dL/dt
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

// Links from node first + i to node first + i + span, i in [0, count): one array pointer per
// quantity and the span as an index offset, so the loop needs few registers (with a pointer per
// end it ran out and reloaded pointers from the stack every iteration).
template <bool ZeroRestLength>
inline void link_forces_of(const double* __restrict x, const double* __restrict y, const double* __restrict z,
                           const double* __restrict u, const double* __restrict v, const double* __restrict w,
                           int span, int count, double k, double c, double rest_length, double* __restrict fx,
                           double* __restrict fy, double* __restrict fz) {
    for (int i = 0; i < count; ++i) {
        const int j = i + span;
        const double dx = x[j] - x[i], dy = y[j] - y[i], dz = z[j] - z[i];
        const double t =
            tension_per_length<ZeroRestLength>(dx, dy, dz, u[j] - u[i], v[j] - v[i], w[j] - w[i], k, c, rest_length);
        fx[i] = t * dx;
        fy[i] = t * dy;
        fz[i] = t * dz;
    }
}

// Force (N) on the first end of the links first + i → first + i + span, i in [0, count).
inline void link_forces(const State& s, int first, int span, int count, double k, double c, double rest_length,
                        double* fx, double* fy, double* fz) {
    const double *x = s.position.x.data() + first, *y = s.position.y.data() + first, *z = s.position.z.data() + first;
    const double *u = s.velocity.x.data() + first, *v = s.velocity.y.data() + first, *w = s.velocity.z.data() + first;
    if (rest_length == 0.0) link_forces_of<true>(x, y, z, u, v, w, span, count, k, c, rest_length, fx, fy, fz);
    else link_forces_of<false>(x, y, z, u, v, w, span, count, k, c, rest_length, fx, fy, fz);
}

}  // namespace tramp
