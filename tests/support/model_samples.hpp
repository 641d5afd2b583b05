// A run of engine `model` as the metrics see it: every sample, the start included, with the
// located instant of a contact change (the integrator tests that judge a located contact).
#pragma once

#include "model/model_engine.hpp"
#include "runs/metrics.hpp"

#include <cmath>

namespace tramp::test {

inline Trajectory model_samples(const Scene& scene, const RunSettings& run) {
    ModelEngine engine(scene, run);
    Trajectory t;
    auto take = [&] {
        const State& s = engine.state();
        Sample sample{s.time, s.ball_position, s.ball_velocity, engine.contacts().nodes, 0, 0, false};
        sample.contact_change_time = engine.contact_change_time();
        t.push_back(sample);
    };
    take();
    for (long k = 0; k < std::lround(run.duration / run.dt); ++k) engine.step(), take();
    return t;
}

// The first sample's phase time in contact: the located instant where the scheme locates it.
inline double first_contact_time(const Trajectory& t) {
    for (const Sample& s : t)
        if (s.contacts > 0) return s.phase_time();
    return NAN;
}

}  // namespace tramp::test
