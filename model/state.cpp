#include "model/state.hpp"

namespace tramp {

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
