// Relaxation stops as soon as an engine diverges (runs/relaxation.hpp): an unstable step that
// stays finite for thousands of steps is caught by the energy rule at the first check, not after
// the whole budget (Bullet at 2.4× its stable dt on seed_rest ran all 2e6 steps before).
#include "runs/relaxation.hpp"

#include "core/observables.hpp"
#include "core/state.hpp"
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
    std::string name() const override { return "growing"; }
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

}  // namespace
}  // namespace tramp
