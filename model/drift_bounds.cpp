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

// One row of nodes: |Δu|, |Δv| and w from their flat positions (u0 + ix·spacing, v_rest, 0),
// with (c, s) = (cos θx, sin θx) and (tx, ty, tz) the plate's translation.
void fold_row(int count, const double* __restrict x, const double* __restrict y, const double* __restrict z,
              double u0, double spacing, double v_rest, double c, double s, double tx, double ty, double tz,
              DriftBounds& bounds) {
    constexpr int kWidth = 4;
    Lanes du_max = {}, dv_max = {}, w_min = {}, w_max = {};
    const Lanes step = {0, 1, 2, 3};
    int ix = 0;
    for (; ix + kWidth <= count; ix += kWidth) {
        Lanes xs, ys, zs;
        __builtin_memcpy(&xs, x + ix, sizeof xs);
        __builtin_memcpy(&ys, y + ix, sizeof ys);
        __builtin_memcpy(&zs, z + ix, sizeof zs);
        const Lanes dy = ys - ty, dz = zs - tz;
        const Lanes u_rest = u0 + (ix + step) * spacing;
        du_max = lanes_max(du_max, lanes_abs(xs - tx - u_rest));
        dv_max = lanes_max(dv_max, lanes_abs(dy * c + dz * s - v_rest));
        const Lanes w = dz * c - dy * s;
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
        const double dy = y[ix] - ty, dz = z[ix] - tz;
        u = std::max(u, std::abs(x[ix] - tx - (u0 + ix * spacing)));
        v = std::max(v, std::abs(dy * c + dz * s - v_rest));
        lo = std::min(lo, dz * c - dy * s);
        hi = std::max(hi, dz * c - dy * s);
    }
    bounds = {u, v, lo, hi};
}

}  // namespace

PlateFrame::PlateFrame(const TrampolineSpec& t)
    : n(t.n), u0(t.local_u(0)), spacing(t.spacing), half_width(t.half_width()), cos_theta(std::cos(t.theta_x)),
      sin_theta(std::sin(t.theta_x)), translation(t.translation) {}

void fold_row_drift(const PlateFrame& f, int iy, const State& s, int row, DriftBounds& bounds) {
    const double v_rest = iy * f.spacing - f.half_width;   // TrampolineSpec::local_v
    fold_row(f.n, s.position.x.data() + row, s.position.y.data() + row, s.position.z.data() + row, f.u0, f.spacing,
             v_rest, f.cos_theta, f.sin_theta, f.translation.x(), f.translation.y(), f.translation.z(), bounds);
}

DriftBounds drift_bounds(const TrampolineSpec& t, const State& s, int offset) {
    const PlateFrame frame(t);
    DriftBounds bounds;
    for (int iy = 0; iy < t.n; ++iy) fold_row_drift(frame, iy, s, offset + iy * t.n, bounds);
    return bounds;
}

}  // namespace tramp
