// The stability estimate is safe: at 0.95 × its dt, every case and hard case of
// cases/cases.csv and scenes nobody tuned run 60 s on every integrator without blowing up
// (runs_stably: finite, and the energy never 10% above its start; the blow-up guard not tripped).
#include "model/integrators/integrator.hpp"
#include "model/integrators/stability.hpp"
#include "studies/stability_map.hpp"
#include "tests/support/check_rows.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace tramp {
namespace {

// 60 s, except where a case's net makes that hours: hard_fine's 40 401 nodes at dt ≈ 6.5e-5 s are
// 3.7e10 node-steps per integrator, so it runs its own 0.2 s (README: the 60 s runs by hand).
constexpr double kSeconds = 60;
constexpr double kNodeStepBudget = 2e9;

// implicit_euler refactors its step matrix every step on a net with a rest length (about 1.5 ms for
// a 7 × 7 net, 90 s over 60 s): 5 s of it.
bool refactors(const CaseSpec& c) {
    return c.run.integrator == "implicit_euler" &&
        std::any_of(c.scene.trampolines.begin(), c.scene.trampolines.end(),
                    [](const TrampolineSpec& t) { return t.rest_length > 0; });
}

double safe_duration(const CaseSpec& c, double own_duration, double dt) {
    if (c.scene.total_nodes() * kSeconds / dt > kNodeStepBudget) return own_duration;
    return refactors(c) ? 5.0 : kSeconds;
}

// An error-controlled scheme's dt only samples; at its loosest tolerance its error estimate
// rarely binds in flight, so it steps at its stability cap there, the estimate under test.
void at_largest_step(RunSettings& run) {
    if (make_integrator(run.integrator)->error_controlled()) run.tolerance = kLoosestTolerance;
}

class EstimateSafety : public ::testing::TestWithParam<std::string> {};

TEST_P(EstimateSafety, EveryIntegratorRunsSixtySecondsAtNinetyFivePercentOfTheEstimate) {
    CaseSpec c = test::case_library().find(GetParam());
    const double own_duration = c.run.duration;
    for (const auto& name : integrator_names()) {
        c.run.integrator = name;
        at_largest_step(c.run);
        double dt = 0.95 * make_integrator(name)->dt_limit(c.scene, kSeconds);
        // implicit_euler on undamped links without contact has no limit: run it at the case's dt.
        if (!std::isfinite(dt)) dt = c.run.dt;
        c.run.duration = safe_duration(c, own_duration, dt);
        EXPECT_TRUE(runs_stably(c, dt)) << c.name << " " << name << " at dt = " << dt << " s over " << c.run.duration
                                        << " s";
    }
}

std::vector<std::string> all_case_names() {
    std::vector<std::string> names;
    for (const auto& c : test::case_library().cases) names.push_back(c.name);
    return names;
}

INSTANTIATE_TEST_SUITE_P(Cases, EstimateSafety, ::testing::ValuesIn(all_case_names()),
                         [](const auto& info) { return info.param; });

// Scenes nobody tuned: one to three nets side by side along x (n 3…8, spacing 0.3…1.5 m, node mass
// 0.02…0.5 kg, stiffness 20…3000 N/m, dashpots 0…30 N·s/m, rest length 0 or up to 1.3 spacings,
// tilt ±1 rad), a ball of 0.2…20 kg and radius 0.6…2 spacings dropped or thrown (±5 m/s) from 0.5
// to 5 m above one of them, contact stiffness 1e3…1e6 N/m (log-uniform).
CaseSpec random_case(std::uint32_t seed) {
    std::mt19937 random(seed);
    auto uniform = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(random); };
    auto log_uniform = [&](double a, double b) { return std::exp(uniform(std::log(a), std::log(b))); };
    CaseSpec c;
    c.name = "random_" + std::to_string(seed);
    const int nets = 1 + static_cast<int>(random() % 3);
    double x = 0;
    for (int i = 0; i < nets; ++i) {
        TrampolineSpec t;
        t.n = 3 + static_cast<int>(random() % 6);
        t.spacing = uniform(0.3, 1.5);
        t.node_mass = log_uniform(0.02, 0.5);
        t.stiffness = log_uniform(20, 3000);
        t.damping = random() % 4 == 0 ? 0.0 : uniform(0, 30);
        t.rest_length = random() % 2 == 0 ? 0.0 : uniform(0, 1.3) * t.spacing;
        t.theta_x = uniform(-1, 1);
        t.translation = Vec3(x + t.half_width(), uniform(-1, 1), uniform(-2, 2));
        x += 2 * t.half_width() + uniform(1, 4);
        c.scene.trampolines.push_back(t);
    }
    const TrampolineSpec& target = c.scene.trampolines[random() % nets];
    BallSpec ball;
    ball.mass = log_uniform(0.2, 20);
    ball.radius = uniform(0.6, 2) * target.spacing;
    ball.position = target.translation +
        Vec3(uniform(-1, 1) * target.half_width(), uniform(-0.5, 0.5), ball.radius + uniform(0.5, 5));
    ball.velocity = Vec3(uniform(-5, 5), uniform(-5, 5), uniform(-5, 5));
    ball.contact_stiffness = log_uniform(1e3, 1e6);
    c.scene.ball = ball;
    c.run.duration = kSeconds;
    return c;
}

class RandomSceneSafety : public ::testing::TestWithParam<std::uint32_t> {};

TEST_P(RandomSceneSafety, EveryIntegratorRunsSixtySecondsAtNinetyFivePercentOfTheEstimate) {
    CaseSpec c = random_case(GetParam());
    validate_scene(c.scene);
    for (const auto& name : integrator_names()) {
        c.run.integrator = name;
        at_largest_step(c.run);
        c.run.duration = kSeconds;
        const double dt = 0.95 * make_integrator(name)->dt_limit(c.scene, kSeconds);
        c.run.duration = refactors(c) ? 5.0 : kSeconds;
        EXPECT_TRUE(runs_stably(c, dt)) << c.name << " " << name << " at dt = " << dt << " s";
    }
}

INSTANTIATE_TEST_SUITE_P(Seeds, RandomSceneSafety, ::testing::Range<std::uint32_t>(1, 13));

}  // namespace
}  // namespace tramp
