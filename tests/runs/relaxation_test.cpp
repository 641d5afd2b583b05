// Relaxation stops as soon as an engine diverges (runs/relaxation.hpp): an unstable step that
// stays finite for thousands of steps is caught by the energy rule at the first check, not after
// the whole budget (Bullet at 2.4× its stable dt on seed_rest ran all 2e6 steps before).
#include "runs/relaxation.hpp"

#include "core/observables.hpp"
#include "core/state.hpp"
#include "exact/equilibrium.hpp"
#include "model/model_engine.hpp"
#include "runs/relaxation_ladder.hpp"
#include "runs/static_problem.hpp"
#include "tests/support/test_scenes.hpp"

#include <gtest/gtest.h>

namespace tramp {
namespace {

// An unstable scheme in its plainest form: every step multiplies each velocity by 1.5 and moves
// the nodes by it. Speeds stay finite for ~1750 steps (1.5^1750 ≈ 1e308).
class GrowingEngine : public Engine {
public:
    explicit GrowingEngine(const Scene& scene) : scene_(scene), state_(initial_state(scene)) {
        state_.velocity.z.setConstant(0.01);
    }
    const EngineTraits& traits() const override { return engine_traits(EngineId::model); }  // a dynamic engine
    void step() override {
        state_.velocity.z *= 1.5;
        state_.position.z += dt() * state_.velocity.z;
        state_.time += dt();
    }
    const State& state() const override { return state_; }
    const Scene& scene() const override { return scene_; }
    double dt() const override { return 1e-3; }
    void remove_kinetic_energy() override { state_.velocity.z.setZero(); }
    void release_ball_now() override {}

private:
    Scene scene_;
    State state_;
};

TEST(Relaxation, AnEngineWhoseEnergyRunsAwayIsDivergedAtTheFirstEnergyCheck) {
    GrowingEngine engine(test::seed_scene(false));
    const RelaxationResult r = relax(engine, 2'000'000);
    EXPECT_TRUE(r.diverged);
    EXPECT_FALSE(r.converged);
    EXPECT_TRUE(std::isfinite(r.max_speed)) << "caught by the energy rule, before any speed overflowed";
    EXPECT_EQ(r.steps, 256);
}

TEST(Relaxation, RunawayIsAHundredTimesTheEnergyScale) {
    EXPECT_FALSE(energy_ran_away(10.0, 10.0 + 100.0 * 11.0));
    EXPECT_TRUE(energy_ran_away(10.0, 10.0 + 100.0 * 11.0 + 1e-9));
    EXPECT_TRUE(energy_ran_away(-10.0, -10.0 + 100.0 * 11.0 + 1e-9)) << "the scale is |E(0)| + 1 J";
    EXPECT_FALSE(energy_ran_away(0.0, 100.0));
}

// seed_loaded at stiffness 505 N/m and the seed's dt 1e-3 s: the ball chatters on its four corner
// nodes and the resets only balance what the contact gains (0.02 m/s for 2e6 steps before the
// stall rule). The rule stops it within a few thousand steps, and half the dt settles.
Scene chattering_loaded_problem() {
    Scene scene = test::seed_scene(true);
    scene.trampolines[0].stiffness = 505;
    return *loaded_problem(scene);
}

TEST(Relaxation, AContactCycleIsAStallNotABudgetSpent) {
    ModelEngine engine(chattering_loaded_problem(), test::run_with_dt(1e-3));
    const RelaxationResult r = relax(engine, 2'000'000);
    EXPECT_TRUE(r.stalled);
    EXPECT_FALSE(r.converged);
    EXPECT_GT(r.max_speed, 1e-4) << "a cycle, not a slow settling";
    // 500 resets at one every 1 to 3 steps, after the highest peak (measured: 1611 steps).
    EXPECT_LT(r.steps, 5000);
}

TEST(Relaxation, HalvingTheDtSettlesAStalledSceneAtTheExactEquilibrium) {
    const Scene problem = chattering_loaded_problem();
    std::unique_ptr<Engine> engine;
    std::vector<double> built;
    const LadderRelaxation ladder = relax_halving_dt(
        [&](double dt) {
            built.push_back(dt);
            return std::make_unique<ModelEngine>(problem, test::run_with_dt(dt));
        },
        1e-3, 2'000'000, engine);
    ASSERT_TRUE(ladder.result.converged);
    EXPECT_EQ(built, (std::vector<double>{1e-3, 5e-4}));
    EXPECT_EQ(ladder.dt, 5e-4);
    EXPECT_FALSE(ladder.budget_spent);
    const EquilibriumResult exact = solve_equilibrium(problem);
    ASSERT_TRUE(exact.converged);
    const StaticMeasures relaxed = measure_static(problem, engine->state());
    const StaticMeasures solved = measure_static(problem, exact.state);
    // cases/checks.csv's bound for the seed's static metrics against exact (1e-6 relative); the
    // stopping speed 1e-9 m/s leaves ~1e-10 m here (measured 1.9e-8 relative on the sag).
    EXPECT_NEAR(relaxed.sag, solved.sag, 1e-6 * std::abs(solved.sag));
    EXPECT_NEAR(relaxed.ball_height, solved.ball_height, 1e-6 * std::abs(solved.ball_height));
}

TEST(Relaxation, ABudgetSpentOverTheAttemptsIsSaid) {
    const Scene problem = chattering_loaded_problem();
    std::unique_ptr<Engine> engine;
    const LadderRelaxation ladder = relax_halving_dt(
        [&](double dt) { return std::make_unique<ModelEngine>(problem, test::run_with_dt(dt)); }, 1e-3, 300, engine);
    EXPECT_FALSE(ladder.result.converged);
    EXPECT_TRUE(ladder.budget_spent);
    EXPECT_EQ(ladder.steps, 300);
}

TEST(Relaxation, EverySchemeSettlesTheSeedNetWithinTheSettlingTimeAtAnyDt) {
    // The budget is simulated time (runs/relaxation.hpp): kinetic damping settles the net in a few
    // periods of its slowest mode whatever the scheme and dt, so each settles before T_settle.
    const Scene problem = rest_problem(test::seed_scene(false));
    for (const char* scheme : {"symplectic_euler", "rk4", "adaptive"})
        for (double dt : {1e-3, 2.5e-4}) {
            RunSettings run = test::run_with_dt(dt);
            run.integrator = scheme;
            ModelEngine engine(problem, run);
            const RelaxationResult r = relax(engine, relaxation_budget(problem, dt));
            EXPECT_TRUE(r.converged) << scheme << " at " << dt;
            EXPECT_LE(engine.state().time, relaxation_settling_seconds(problem)) << scheme << " at " << dt;
        }
}

TEST(Relaxation, TheBudgetCoversTwiceTheSettlingTimeOfAFineNetAtASmallDt) {
    // hard_fine's net (201 × 201 nodes of 9e-5 kg on 500 N/m links) at its dt of 2e-5 s: 5e8
    // node-steps alone would stop it at 0.25 s, before the 0.3 s it takes to settle.
    Scene fine;
    TrampolineSpec net;
    net.n = 201, net.node_mass = 9e-5, net.stiffness = 500;
    fine.trampolines = {net};
    for (double dt : {2e-5, 1e-4})
        EXPECT_GE(static_cast<double>(relaxation_budget(fine, dt)) * dt, 2 * relaxation_settling_seconds(fine)) << dt;
    EXPECT_EQ(relaxation_budget(test::seed_scene(false), 1e-3), 2'000'000) << "a small net keeps the step cap";
}

}  // namespace
}  // namespace tramp
