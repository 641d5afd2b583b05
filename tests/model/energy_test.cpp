#include "core/observables.hpp"
#include "model/forces.hpp"
#include "model/model_engine.hpp"
#include "tests/support/test_scenes.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace tramp {
namespace {

// Symplectic Euler keeps positions at t_k and velocities at t_k − dt/2. Its exact invariant on a
// linear undamped system is the energy with the kinetic part taken as ½·m·v_k·v_{k+1}, the
// product of the half-step velocities on either side of t_k (v_{k+1} = v_k + dt·F(x_k)/m). The
// plain ½·m·v_k² oscillates around it by O(ω·dt); this one shows what the scheme really does.
double staggered_energy(const Scene& s, const ForceModel& model, const State& state, double dt) {
    Forces f;
    model.evaluate(state, f);
    Energy e = energy(s, state);
    double kinetic = 0;
    for (int i = 0; i < state.velocity.size(); ++i) {
        const double inverse_mass = model.inverse_mass()[i];
        if (inverse_mass == 0) continue;
        const Vec3 v = state.velocity.at(i);
        kinetic += 0.5 / inverse_mass * v.dot(v + dt * inverse_mass * f.node.at(i));
    }
    if (s.ball) {
        const Vec3 v = state.ball_velocity;
        kinetic += 0.5 * s.ball->mass * v.dot(v + dt * model.ball_inverse_mass() * f.ball);
    }
    return e.total() - e.kinetic + kinetic;
}

struct EnergyRun {
    double max_plain_gain = -INFINITY;  // max (E − E0)/E0
    double max_staggered_gain = -INFINITY;  // the same for the staggered energy
    double max_deviation_first_half = 0, max_deviation_second_half = 0;  // |E − E0|/E0
};

EnergyRun run_energy(const Scene& s, double dt, double duration) {
    ModelEngine engine(s, test::run_with_dt(dt));
    const ForceModel& model = engine.force_model();
    const double e0 = energy(s, engine.state()).total();
    const double s0 = staggered_energy(s, model, engine.state(), dt);
    EnergyRun run;
    const long steps = std::lround(duration / dt);
    for (long k = 1; k <= steps; ++k) {
        engine.step();
        const double e = energy(s, engine.state()).total();
        run.max_plain_gain = std::max(run.max_plain_gain, (e - e0) / e0);
        run.max_staggered_gain =
            std::max(run.max_staggered_gain, (staggered_energy(s, model, engine.state(), dt) - s0) / s0);
        double& half = k <= steps / 2 ? run.max_deviation_first_half : run.max_deviation_second_half;
        half = std::max(half, std::abs(e - e0) / e0);
    }
    return run;
}

TEST(Energy, UndampedContactFreeNetKeepsItsEnergyBounded) {
    // No dashpot, no ball: a symplectic scheme's energy error oscillates without drift, so the
    // second half of a long run deviates no more than the first (50% slack for the beat of modes).
    Scene s = test::seed_scene(false);
    s.trampolines[0].damping = 0;
    const EnergyRun run = run_energy(s, 1e-3, 20.0);
    EXPECT_LT(run.max_deviation_second_half, 1.5 * run.max_deviation_first_half);
    EXPECT_LT(run.max_deviation_second_half, 1e-6);  // measured 5e-8 at dt = 1e-3 (O(ω·dt))
}

TEST(Energy, DampedSceneNeverGainsEnergyAboveRoundOff) {
    // With dashpots the scheme's own energy may only fall. 1e-13 relative is round-off of an
    // energy summed over ~100 links of 250 J each (measured: 2e-16 without ball, 3e-16 with).
    for (bool with_ball : {false, true}) {
        const EnergyRun run = run_energy(test::seed_scene(with_ball), 1e-3, 3.0);
        EXPECT_LT(run.max_staggered_gain, 1e-13) << (with_ball ? "with ball" : "no ball");
    }
}

TEST(Energy, PlainEnergyGainOfTheSeedSchemeIsFirstOrderInDt) {
    // The plain ½·m·v² energy of symplectic Euler rises above E(0) by O(dt) (docs/metrics.md calls that a
    // defect of the integrator): ten times smaller dt must give at least five times less gain
    // (measured 10.5× without the ball).
    const Scene s = test::seed_scene(false);
    const double coarse = run_energy(s, 1e-3, 3.0).max_plain_gain;
    const double fine = run_energy(s, 1e-4, 3.0).max_plain_gain;
    EXPECT_GT(coarse, 0);
    EXPECT_LT(fine, coarse / 5);
}

}  // namespace
}  // namespace tramp
