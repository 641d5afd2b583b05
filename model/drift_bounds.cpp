#include "model/drift_bounds.hpp"

#include <algorithm>
#include <cmath>

namespace tramp {

namespace {

// Written on four-wide GCC vector types: the compiler does not vectorise a max/min reduction on
// doubles by itself without -ffast-math (NaN and −0 rules), and this fold runs every step a ball
// exists.
using Lanes = double __attribute__((vector_size(32)));

inline Lanes lanes_abs(Lanes a) { return a < 0 ? -a : a; }
inline Lanes lanes_max(Lanes a, Lanes b) { return a > b ? a : b; }
inline Lanes lanes_min(Lanes a, Lanes b) { return a < b ? a : b; }

// One row of nodes: |Δu|, |Δv| and w from their flat positions, with flat_x[ix] the flat world x
// (the rotation about x leaves it unchanged), v_rest the row's local v, (c, s) = (cos θx, sin θx)
// and (ty, tz) the plate's translation. An unrotated plate (c = 1, s = 0) skips the products,
// which changes no value: dy·1 + dz·0 = dy. `InPlane` false folds only w.
template <bool InPlane, bool Rotated>
void fold_row(int count, const double* __restrict x, const double* __restrict y, const double* __restrict z,
              const double* __restrict flat_x, double v_rest, double c, double s, double ty, double tz,
              DriftBounds& bounds) {
    constexpr int kWidth = 4;
    auto drift = [&](auto xs, auto ys, auto zs, auto fx, auto& du, auto& dv, auto& w) {
        const auto dy = ys - ty, dz = zs - tz;
        if constexpr (InPlane) du = xs - fx;
        if constexpr (Rotated) {
            if constexpr (InPlane) dv = dy * c + dz * s - v_rest;
            w = dz * c - dy * s;
        } else {
            if constexpr (InPlane) dv = dy - v_rest;
            w = dz;
        }
    };
    Lanes du_max = {}, dv_max = {}, w_min = {}, w_max = {};
    int ix = 0;
    for (; ix + kWidth <= count; ix += kWidth) {
        Lanes xs = {}, ys, zs, fx = {};
        if constexpr (InPlane) {
            __builtin_memcpy(&xs, x + ix, sizeof xs);
            __builtin_memcpy(&fx, flat_x + ix, sizeof fx);
        }
        __builtin_memcpy(&ys, y + ix, sizeof ys);
        __builtin_memcpy(&zs, z + ix, sizeof zs);
        Lanes du = {}, dv = {}, w;
        drift(xs, ys, zs, fx, du, dv, w);
        if constexpr (InPlane) {
            du_max = lanes_max(du_max, lanes_abs(du));
            dv_max = lanes_max(dv_max, lanes_abs(dv));
        }
        w_min = lanes_min(w_min, w);
        w_max = lanes_max(w_max, w);
    }
    double u = bounds.in_plane_u, v = bounds.in_plane_v, lo = bounds.normal_min, hi = bounds.normal_max;
    for (int lane = 0; lane < kWidth; ++lane) {
        u = std::max(u, du_max[lane]);
        v = std::max(v, dv_max[lane]);
        lo = std::min(lo, w_min[lane]);
        hi = std::max(hi, w_max[lane]);
    }
    for (; ix < count; ++ix) {
        double du = 0, dv = 0, w;
        drift(InPlane ? x[ix] : 0.0, y[ix], z[ix], InPlane ? flat_x[ix] : 0.0, du, dv, w);
        u = std::max(u, std::abs(du));
        v = std::max(v, std::abs(dv));
        lo = std::min(lo, w);
        hi = std::max(hi, w);
    }
    bounds = {u, v, lo, hi, InPlane};
}

}  // namespace

PlateFrame::PlateFrame(const TrampolineSpec& t)
    : n(t.n),
      spacing(t.spacing),
      half_width(t.half_width()),
      cos_theta(std::cos(t.theta_x)),
      sin_theta(std::sin(t.theta_x)),
      rotated(t.theta_x != 0.0),
      translation(t.translation) {
    flat_x.resize(n);
    // TrampolineSpec::to_world's x: the rotation about x leaves u as it is.
    for (int ix = 0; ix < n; ++ix) flat_x[ix] = t.local_u(ix) + t.translation.x();
}

void fold_row_drift(const PlateFrame& f, int iy, const State& s, int row, DriftBounds& bounds, bool in_plane) {
    const double v_rest = iy * f.spacing - f.half_width;  // TrampolineSpec::local_v
    const double *x = s.position.x.data() + row, *y = s.position.y.data() + row, *z = s.position.z.data() + row;
    const double c = f.cos_theta, sn = f.sin_theta, ty = f.translation.y(), tz = f.translation.z();
    const double* fx = f.flat_x.data();
    if (in_plane) {
        if (f.rotated)
            fold_row<true, true>(f.n, x, y, z, fx, v_rest, c, sn, ty, tz, bounds);
        else
            fold_row<true, false>(f.n, x, y, z, fx, v_rest, c, sn, ty, tz, bounds);
    } else {
        if (f.rotated)
            fold_row<false, true>(f.n, x, y, z, fx, v_rest, c, sn, ty, tz, bounds);
        else
            fold_row<false, false>(f.n, x, y, z, fx, v_rest, c, sn, ty, tz, bounds);
    }
}

DriftBounds drift_bounds(const PlateFrame& frame, const State& s, int offset) {
    DriftBounds bounds;
    for (int iy = 0; iy < frame.n; ++iy) fold_row_drift(frame, iy, s, offset + iy * frame.n, bounds);
    return bounds;
}

}  // namespace tramp
