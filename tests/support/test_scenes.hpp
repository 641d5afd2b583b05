// Small scenes shared by the model tests.
#pragma once

#include "core/scene.hpp"
#include "core/state.hpp"

#include <cstdint>
#include <random>

namespace tramp::test {

// The seed net (docs/tables.md defaults) with or without the seed ball.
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

// A net with every free node moved randomly (positions and velocities).
inline State shaken_state(const Scene& s, std::uint32_t seed, double amplitude) {
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> uniform(-amplitude, amplitude);
    State state = initial_state(s);
    for (int i = 0; i < state.position.size(); ++i) {
        state.position.set(i, state.position.at(i) + Vec3(uniform(random), uniform(random), uniform(random)));
        state.velocity.set(i, Vec3(uniform(random), uniform(random), uniform(random)));
    }
    return state;
}

}  // namespace tramp::test
