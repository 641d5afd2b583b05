// Loaded scenes nobody tuned: the static equilibrium is found on every one whose dynamics are
// stable. Each scene is drawn over the ranges users draw (stiffness 200–1000 N/m, damping 0–15
// N·s/m, node mass 0.05–0.2 kg, ball mass 0.2–2 kg, contact stiffness 3e4–3e5 N/m, rest length up
// to half the spacing, n 5–15, spacing 0.5–1.5 m; flat, since a frictionless ball has no resting
// state on a tilted net) and run at a dt the model's estimate accepts (0.3 to 1 times it); model,
// bullet and mujoco must settle and equal `exact`. bullet_native (another contact law, whose
// distance is not bounded) is left out: its relaxation of these scenes took four minutes.
#include "model/integrators/integrator.hpp"
#include "runs/engine_factory.hpp"
#include "runs/metrics.hpp"
#include "runs/parallel.hpp"
#include "runs/runner.hpp"
#include "runs/static_problem.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <random>
#include <sstream>

namespace tramp {
namespace {

constexpr int kScenes = 100;

// The checks of cases/checks.csv hold bullet to 1e-6 relative of exact on the seed's static
// metrics; the relaxation stops at 1e-9 m/s, so a node is within ~1e-9 m/s / ω_min (≤ 1e-9 m on
// these nets, whose slowest loaded mode is above 1 rad/s) of the equilibrium, far inside it.
constexpr double kRelativeTolerance = 1e-6;

CaseSpec drawn_case(int index) {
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

std::string describe(const CaseSpec& c) {
    const TrampolineSpec& t = c.scene.trampolines[0];
    const BallSpec& b = *c.scene.ball;
    std::ostringstream out;
    out << c.name << ": n " << t.n << ", spacing " << t.spacing << " m, node_mass " << t.node_mass << " kg, stiffness "
        << t.stiffness << " N/m, damping " << t.damping << " N*s/m, rest_length " << t.rest_length << " m; ball "
        << b.mass << " kg, radius " << b.radius << " m, contact_stiffness " << b.contact_stiffness << " N/m; dt "
        << c.run.dt << " s";
    return out.str();
}

// The failure or the note that says why a metric is missing.
std::string why(const EngineResult& r) {
    if (!r.failures.empty()) return r.failures.front().message;
    return r.notes.empty() ? std::string() : r.notes.front();
}

struct Outcome {
    EngineResult result;
    double seconds = 0;  // wall time of the loaded stage
};

TEST(DrawnScenes, EveryLoadedSceneSettlesInEveryDynamicEngineAtTheExactEquilibrium) {
    const Stages loaded_only{false, true, false};
    // The first kScenes drawn scenes that `exact` solves. Newton finds no answer on about a third
    // of the drawn scenes ("the tangent stiffness is singular"), where the dynamic engines still
    // settle; those are counted and printed, since they have no reference to be judged against.
    std::vector<CaseSpec> cases;
    std::vector<EngineResult> exact;
    int unsolved = 0;
    for (int i = 0; static_cast<int>(cases.size()) < kScenes; ++i) {
        CaseSpec c = drawn_case(i);
        EngineResult r = run_engine(c, "exact", {}, loaded_only);
        if (!find_metric(r.metrics, "loaded_sag")) {
            ++unsolved;
            std::printf("exact has no answer on %s: %s\n", describe(c).c_str(), why(r).c_str());
            continue;
        }
        cases.push_back(std::move(c));
        exact.push_back(std::move(r));
    }
    std::vector<std::string> engines = {"model"};
    if (bullet_available()) engines.push_back("bullet");
    if (mujoco_available()) engines.push_back("mujoco");
    std::vector<Outcome> outcomes(cases.size() * engines.size());
    parallel_for(static_cast<int>(outcomes.size()), 2, [&](int k) {
        const auto start = std::chrono::steady_clock::now();
        outcomes[k].result = run_engine(cases[k / engines.size()], engines[k % engines.size()], {}, loaded_only);
        outcomes[k].seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    });
    std::vector<double> engine_seconds(engines.size());
    for (std::size_t k = 0; k < outcomes.size(); ++k) engine_seconds[k % engines.size()] += outcomes[k].seconds;
    for (std::size_t e = 0; e < engines.size(); ++e)
        std::printf("%s: %.1f s over the %d scenes\n", engines[e].c_str(), engine_seconds[e], kScenes);
    double slowest = 0, farthest = 0;
    std::string slowest_what;
    for (std::size_t s = 0; s < cases.size(); ++s) {
        for (std::size_t e = 0; e < engines.size(); ++e) {
            const Outcome& o = outcomes[s * engines.size() + e];
            if (o.seconds > slowest) slowest = o.seconds, slowest_what = describe(cases[s]) + ", " + engines[e];
            for (const char* metric : {"loaded_sag", "ball_rest_z"}) {
                const double reference = *find_metric(exact[s].metrics, metric);
                const auto value = find_metric(o.result.metrics, metric);
                EXPECT_TRUE(value) << describe(cases[s]) << ": " << engines[e] << " has no " << metric << ": "
                                   << why(o.result);
                if (!value) continue;
                const double distance = std::abs(*value - reference) / std::abs(reference);
                farthest = std::max(farthest, distance);
                EXPECT_LE(distance, kRelativeTolerance) << describe(cases[s]) << ": " << engines[e] << " " << metric;
            }
        }
    }
    std::printf(
        "%d drawn scenes (%d more that exact does not solve): slowest loaded stage %.2f s (%s); largest "
        "distance to exact %.3g\n",
        kScenes, unsolved, slowest, slowest_what.c_str(), farthest);
}

}  // namespace
}  // namespace tramp
