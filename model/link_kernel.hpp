// The spring–dashpot force (force_laws.hpp) of a run of consecutive links, in one contiguous loop over the node
// arrays (vectorises): shared by LinkTerm's whole-net pass and the row sweep (row_sweep.hpp).
#pragma once

#include "core/state.hpp"
#include "model/force_laws.hpp"

namespace tramp {

// Links from node first + i to node first + i + span, i in [0, count): one array pointer per
// quantity and the span as an index offset, so the loop needs few registers (with a pointer per
// end it ran out and reloaded pointers from the stack every iteration).
template <bool ZeroRestLength>
inline void link_forces_of(const double* __restrict x, const double* __restrict y, const double* __restrict z,
                           const double* __restrict u, const double* __restrict v, const double* __restrict w, int span,
                           int count, double k, double c, double rest_length, double* __restrict fx,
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
    if (rest_length == 0.0)
        link_forces_of<true>(x, y, z, u, v, w, span, count, k, c, rest_length, fx, fy, fz);
    else
        link_forces_of<false>(x, y, z, u, v, w, span, count, k, c, rest_length, fx, fy, fz);
}

}  // namespace tramp
