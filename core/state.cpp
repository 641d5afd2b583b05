#include "core/state.hpp"

namespace tramp {

namespace {

// x − x is 0 for a finite x and NaN for NaN or ±∞; NaN survives every later addition, so one sum
// per lane tells. Four lanes of GCC vector type: the compiler will not reassociate a plain sum.
bool finite_everywhere(const Eigen::ArrayXd& values) {
    using Lanes = double __attribute__((vector_size(32)));
    const double* v = values.data();
    const long count = values.size();
    Lanes sum = {};
    long i = 0;
    for (; i + 4 <= count; i += 4) {
        Lanes lanes;
        __builtin_memcpy(&lanes, v + i, sizeof lanes);
        sum += lanes - lanes;
    }
    double total = sum[0] + sum[1] + sum[2] + sum[3];
    for (; i < count; ++i) total += v[i] - v[i];
    return total == 0.0;
}

}  // namespace

bool NodeArrays::all_finite() const { return finite_everywhere(x) && finite_everywhere(y) && finite_everywhere(z); }

NodeArrays flat_positions(const Scene& scene) {
    NodeArrays p;
    p.resize(scene.total_nodes());
    int id = 0;
    for (const auto& t : scene.trampolines)
        for (int iy = 0; iy < t.n; ++iy)
            for (int ix = 0; ix < t.n; ++ix) p.set(id++, t.flat_position(ix, iy));
    return p;
}

State initial_state(const Scene& scene) {
    State s;
    s.position = flat_positions(scene);
    s.velocity.resize(scene.total_nodes());
    s.velocity.set_zero();
    if (scene.ball) s.ball_position = scene.ball->position;
    return s;
}

}  // namespace tramp
