// Loaded scenes nobody tuned: the static equilibrium is found on every one whose dynamics are
// stable. Each scene is drawn over the ranges users draw (stiffness 200–1000 N/m, damping 0–15
// N·s/m, node mass 0.05–0.2 kg, ball mass 0.2–2 kg, contact stiffness 3e4–3e5 N/m, rest length up
// to half the spacing, n 5–15, spacing 0.5–1.5 m; flat, since a frictionless ball has no resting
// state on a tilted net) and run at a dt the model's estimate accepts (0.3 to 1 times it). On draws
// 0–136, fixed, `exact` must solve every scene `model` settles and equal it; bullet and mujoco
// must settle and equal `exact` on draws 0–99 (their relaxation is most of the test's cost).
// bullet_native (another contact law, whose distance is not bounded) is left out: its relaxation
// of these scenes took four minutes. TRAMP_DRAWS=N runs draws 0 to N − 1 of exact and model instead
// (docs/metrics.md states a longer run's result).
#include "tests/support/drawn_scenes.hpp"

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
#include <cstdlib>
#include <sstream>

namespace tramp {
namespace {

using test::drawn_case;  // tests/support/drawn_scenes.hpp

constexpr int kDraws = 137;  // draws 0–136 of exact and model
constexpr int kDynamicDraws = 100;  // draws 0–99 of bullet and mujoco

int draws() {
    const char* n = std::getenv("TRAMP_DRAWS");
    return n ? std::max(1, std::atoi(n)) : kDraws;
}

// The checks of cases/checks.csv hold bullet to 1e-6 relative of exact on the seed's static
// metrics; the relaxation stops at 1e-9 m/s, so a node is within ~1e-9 m/s / ω_min (≤ 1e-9 m on
// these nets, whose slowest loaded mode is above 1 rad/s) of the equilibrium, far inside it.
constexpr double kRelativeTolerance = 1e-6;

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

// The engines run on draw `draw`: exact and model on every draw, bullet and mujoco on the first
// kDynamicDraws.
std::vector<std::string> engines_of_draw(int draw) {
    std::vector<std::string> engines = {"exact", "model"};
    if (draw >= kDynamicDraws) return engines;
    if (bullet_available()) engines.push_back("bullet");
    if (mujoco_available()) engines.push_back("mujoco");
    return engines;
}

// Every engine's loaded stage on every draw, two at a time, timed.
std::vector<std::vector<Outcome>> run_draws(const std::vector<CaseSpec>& cases) {
    std::vector<std::pair<int, int>> jobs;  // (draw, engine index)
    std::vector<std::vector<Outcome>> outcomes(cases.size());
    for (int d = 0; d < static_cast<int>(cases.size()); ++d) {
        outcomes[d].resize(engines_of_draw(d).size());
        for (int e = 0; e < static_cast<int>(outcomes[d].size()); ++e) jobs.emplace_back(d, e);
    }
    const Stages loaded_only{false, true, false};
    parallel_for(static_cast<int>(jobs.size()), 2, [&](int k) {
        const auto [d, e] = jobs[k];
        const auto start = std::chrono::steady_clock::now();
        outcomes[d][e].result = run_engine(cases[d], engines_of_draw(d)[e], {}, loaded_only);
        outcomes[d][e].seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    });
    return outcomes;
}

TEST(DrawnScenes, ExactSolvesEverySceneTheModelSettlesAndEveryDynamicEngineEqualsIt) {
    std::vector<CaseSpec> cases;
    for (int i = 0; i < draws(); ++i) cases.push_back(drawn_case(i));
    const std::vector<std::vector<Outcome>> outcomes = run_draws(cases);
    double slowest = 0, farthest = 0;
    std::string slowest_what;
    int settled = 0;
    for (std::size_t d = 0; d < cases.size(); ++d) {
        const std::vector<std::string> engines = engines_of_draw(static_cast<int>(d));
        const EngineResult& exact = outcomes[d][0].result;
        // The model settles every draw (the dt is within its estimate, the ball rests in a cell);
        // exact must find that equilibrium: none of draws 0–999 is an unstable one (docs/metrics.md).
        EXPECT_TRUE(find_metric(outcomes[d][1].result.metrics, "loaded_sag"))
            << describe(cases[d]) << ": model did not settle: " << why(outcomes[d][1].result);
        settled += find_metric(outcomes[d][1].result.metrics, "loaded_sag").has_value();
        for (std::size_t e = 1; e < engines.size(); ++e) {
            const Outcome& o = outcomes[d][e];
            if (o.seconds > slowest) slowest = o.seconds, slowest_what = describe(cases[d]) + ", " + engines[e];
            for (const char* metric : {"loaded_sag", "ball_rest_z"}) {
                const auto value = find_metric(o.result.metrics, metric);
                const auto reference = find_metric(exact.metrics, metric);
                EXPECT_TRUE(value) << describe(cases[d]) << ": " << engines[e] << " has no " << metric << ": "
                                   << why(o.result);
                EXPECT_TRUE(reference || !value) << describe(cases[d]) << ": exact has no " << metric << " where "
                                                 << engines[e] << " settled: " << why(exact);
                if (!value || !reference) continue;
                const double distance = std::abs(*value - *reference) / std::abs(*reference);
                farthest = std::max(farthest, distance);
                EXPECT_LE(distance, kRelativeTolerance) << describe(cases[d]) << ": " << engines[e] << " " << metric;
            }
        }
    }
    std::printf(
        "%zu drawn scenes, %d settled by model and solved by exact: slowest loaded stage %.2f s (%s); "
        "largest distance to exact %.3g\n",
        cases.size(), settled, slowest, slowest_what.c_str(), farthest);
}

}  // namespace
}  // namespace tramp
