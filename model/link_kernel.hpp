// The spring–dashpot force of a run of consecutive links, in one contiguous loop over the node
// arrays (vectorises): shared by LinkTerm's whole-net pass and the row sweep (row_sweep.hpp).
#pragma once

#include "model/state.hpp"

#include <algorithm>
#include <cmath>

namespace tramp {

struct LinkEnds {
    const double *xa, *ya, *za, *ua, *va, *wa;   // first node: position (m), velocity (m/s)
    const double *xb, *yb, *zb, *ub, *vb, *wb;   // second node
};

inline LinkEnds link_ends(const State& s, int first, int second) {
    return {s.position.x.data() + first,  s.position.y.data() + first,  s.position.z.data() + first,
            s.velocity.x.data() + first,  s.velocity.y.data() + first,  s.velocity.z.data() + first,
            s.position.x.data() + second, s.position.y.data() + second, s.position.z.data() + second,
            s.velocity.x.data() + second, s.velocity.y.data() + second, s.velocity.z.data() + second};
}

// Force on the first end of `count` consecutive links: (T/L)·d with d = X_b − X_a.
// T/L = k·(1 − L0/L) + c·(d·ḋ)/L²; with L0 = 0 no square root is needed.
inline void link_forces(const LinkEnds& e, int count, double k, double c, double rest_length,
                        double* __restrict fx, double* __restrict fy, double* __restrict fz) {
    if (rest_length == 0.0) {
        for (int i = 0; i < count; ++i) {
            const double dx = e.xb[i] - e.xa[i], dy = e.yb[i] - e.ya[i], dz = e.zb[i] - e.za[i];
            const double du = e.ub[i] - e.ua[i], dv = e.vb[i] - e.va[i], dw = e.wb[i] - e.wa[i];
            const double length2 = dx * dx + dy * dy + dz * dz;
            // Coincident ends have no direction; the floor keeps 1/L² finite there, where d = 0
            // makes the force 0 anyway. A max, not a branch, so the loop vectorises.
            const double inv_length2 = 1.0 / std::max(length2, 1e-300);
            const double tension_per_length = k + c * (dx * du + dy * dv + dz * dw) * inv_length2;
            fx[i] = tension_per_length * dx;
            fy[i] = tension_per_length * dy;
            fz[i] = tension_per_length * dz;
        }
        return;
    }
    for (int i = 0; i < count; ++i) {
        const double dx = e.xb[i] - e.xa[i], dy = e.yb[i] - e.ya[i], dz = e.zb[i] - e.za[i];
        const double du = e.ub[i] - e.ua[i], dv = e.vb[i] - e.va[i], dw = e.wb[i] - e.wa[i];
        const double length2 = dx * dx + dy * dy + dz * dz;
        // Floored like inv_length2 above: finite for any rest length below 1e150 m.
        const double inv_length = 1.0 / std::max(std::sqrt(length2), 1e-150);
        const double tension_per_length =
            k * (1.0 - rest_length * inv_length) + c * (dx * du + dy * dv + dz * dw) * inv_length * inv_length;
        fx[i] = tension_per_length * dx;
        fy[i] = tension_per_length * dy;
        fz[i] = tension_per_length * dz;
    }
}

}  // namespace tramp
