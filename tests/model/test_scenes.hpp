// Small scenes shared by the model tests.
#pragma once

#include "model/scene.hpp"

namespace tramp::test {

// The seed net (spec §3 defaults) with or without the seed ball.
inline Scene seed_scene(bool with_ball) {
    Scene s;
    s.trampolines.push_back(TrampolineSpec{});
    if (with_ball) s.ball = BallSpec{};
    return s;
}

inline RunSettings run_with_dt(double dt) {
    RunSettings r;
    r.dt = dt;
    return r;
}

}  // namespace tramp::test
