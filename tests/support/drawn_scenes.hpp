// The drawn loaded scenes (tests/validation/drawn_scenes_test.cpp, docs/metrics.md): draw `index` of
// the ranges users draw (stiffness 200–1000 N/m, damping 0–15 N·s/m, node mass 0.05–0.2 kg, ball
// mass 0.2–2 kg, contact stiffness 3e4–3e5 N/m, rest length up to half the spacing, n 5–15,
// spacing 0.5–1.5 m; flat), at 0.3 to 1 times the dt the model's estimate accepts.
#pragma once

#include "model/integrators/integrator.hpp"
#include "runs/runner.hpp"
#include "runs/static_problem.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

namespace tramp::test {

inline CaseSpec drawn_case(int index) {
    std::mt19937_64 random(0x5ce9e5u + static_cast<unsigned>(index));
    auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(random); };
    auto log_uniform = [&](double lo, double hi) { return lo * std::pow(hi / lo, uniform(0, 1)); };
    CaseSpec c;
    c.name = "drawn_" + std::to_string(index);
    TrampolineSpec t;
    t.n = std::uniform_int_distribution<int>(5, 15)(random);
    t.spacing = uniform(0.5, 1.5);
    t.node_mass = uniform(0.05, 0.2);
    t.stiffness = log_uniform(200, 1000);
    t.damping = uniform(0, 15);
    t.rest_length = uniform(0, 0.5) * t.spacing;
    c.scene.trampolines = {t};
    BallSpec b;
    b.mass = log_uniform(0.2, 2);
    b.radius = uniform(0.75, 1.5) * t.spacing;  // above a/√2: it cannot slip through a cell
    b.contact_stiffness = log_uniform(3e4, 3e5);
    c.scene.ball = b;
    // The estimate of the scene and of its loaded problem (the ball in contact throughout), both
    // run for the stage; the drawn fraction of the smaller.
    const auto scheme = make_integrator(c.run.integrator);
    const double limit =
        std::min(scheme->dt_limit(c.scene, c.run.duration), scheme->dt_limit(*loaded_problem(c.scene), c.run.duration));
    c.run.dt = uniform(0.3, 1.0) * limit;
    return c;
}

}  // namespace tramp::test
