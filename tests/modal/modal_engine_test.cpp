// `modal` against the model's own integrators on a linear net (they must agree to round-off, being
// the same scheme on the same equations), and `modal_exact` against a hand-derivable net.
#include "modal/modal_engine.hpp"

#include "core/integrator_names.hpp"
#include "model/model_engine.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace tramp {
namespace {

// Not the seed's material: n = 6, spacing 0.4 m, 50 g nodes, 800 N/m links; released flat.
Scene linear_net() {
    TrampolineSpec t;
    t.n = 6;
    t.spacing = 0.4;
    t.node_mass = 0.05;
    t.stiffness = 800;
    t.damping = 0;
    t.rest_length = 0;
    t.translation = Vec3(0.1, 0.2, 0.5);
    Scene s;
    s.trampolines = {t};
    return s;
}

RunSettings run_of(const std::string& integrator, double dt, double duration) {
    RunSettings r;
    r.dt = dt;
    r.duration = duration;
    r.integrator = integrator;
    return r;
}

// The largest distance between the two engines' nodes over a run, and the largest node
// displacement from flat (the motion's scale).
std::pair<double, double> largest_gap(Engine& a, Engine& b, long steps) {
    const NodeArrays flat = flat_positions(a.scene());
    double gap = 0, scale = 0;
    for (long k = 0; k < steps; ++k) {
        a.step();
        b.step();
        for (int i = 0; i < flat.size(); ++i) {
            gap = std::max(gap, (a.state().position.at(i) - b.state().position.at(i)).norm());
            scale = std::max(scale, (a.state().position.at(i) - flat.at(i)).norm());
        }
    }
    return {gap, scale};
}

TEST(ModalEngine, EveryFixedStepIntegratorIsTheModelsToRoundOff) {
    // 500 steps of 1 ms: ω_max·dt = 0.34, inside every scheme's region. The model sums forces of
    // O(k·|r|) and the modes rebuild positions from 16 shapes: each step adds a few ulps of the
    // motion, so 500 steps stay below 1e-11 of it (the bound the vibrating_ checks state).
    const Scene s = linear_net();
    for (const IntegratorTraits& scheme : engine_traits(EngineId::modal).integrators) {
        const std::string_view name = scheme.name;
        const RunSettings run = run_of(std::string(name), 1e-3, 0.5);
        ModelEngine model(s, run);
        const auto modal = make_modal_engine(s, run);
        const auto [gap, scale] = largest_gap(model, *modal, 500);
        EXPECT_GT(scale, 1e-3) << name << ": the net moves";
        EXPECT_LT(gap, 1e-11 * scale) << name;
    }
}

TEST(ModalEngine, AFarBallFliesAsTheModelsBall) {
    Scene s = linear_net();
    s.ball = BallSpec{};
    s.ball->position = Vec3(0, 0, 1000);
    s.ball->velocity = Vec3(0.5, 0, 2);
    s.ball->release_time = 0.1;
    for (const char* name : {"symplectic_euler", "rk4"}) {
        const RunSettings run = run_of(name, 1e-3, 0.5);
        ModelEngine model(s, run);
        const auto modal = make_modal_engine(s, run);
        for (int k = 0; k < 500; ++k) {
            model.step();
            modal->step();
        }
        // Positions near 1000 m: a few ulps of 1000 m per step.
        EXPECT_LT((model.state().ball_position - modal->state().ball_position).norm(), 1e-10) << name;
        EXPECT_LT((model.state().ball_velocity - modal->state().ball_velocity).norm(), 1e-12) << name;
    }
}

TEST(ModalExactEngine, OneFreeNodeOscillatesAboutItsSagAtSqrtFourKOverM) {
    Scene s = linear_net();
    s.trampolines[0].n = 3;
    const TrampolineSpec& t = s.trampolines[0];
    const double omega = std::sqrt(4 * t.stiffness / t.node_mass), sag = t.node_mass * s.gravity / (4 * t.stiffness);
    const double dt = 1e-3;
    const auto exact = make_modal_exact_engine(s, run_of("symplectic_euler", dt, 1.0));
    const int centre = 4;
    for (int k = 1; k <= 1000; ++k) {
        exact->step();
        const double time = k * dt;
        // From flat at rest: z = z_flat − sag·(1 − cos ωt).
        const double z = t.translation.z() - sag * (1 - std::cos(omega * time));
        EXPECT_NEAR(exact->state().position.z[centre], z, 1e-15) << time;
        EXPECT_NEAR(exact->state().velocity.z[centre], -sag * omega * std::sin(omega * time), 1e-13) << time;
        EXPECT_EQ(exact->state().time, time);
    }
}

TEST(ModalExactEngine, ASteppedSchemeConvergesToItAtItsOrder) {
    // rk4's global error falls by 2⁴ per halving of dt: within 10% over a fifth of a second.
    const Scene s = linear_net();
    auto error = [&](double dt) {
        const auto exact = make_modal_exact_engine(s, run_of("rk4", dt, 0.2));
        const auto stepped = make_modal_engine(s, run_of("rk4", dt, 0.2));
        return largest_gap(*exact, *stepped, std::lround(0.2 / dt)).first;
    };
    EXPECT_NEAR(std::log2(error(2e-3) / error(1e-3)), 4.0, 0.4);
}

TEST(ModalEngine, RefusesASceneItCannotPredictWithItsReason) {
    Scene s = linear_net();
    s.trampolines[0].damping = 1;
    EXPECT_THROW(make_modal_engine(s, run_of("rk4", 1e-3, 1)), std::invalid_argument);
    EXPECT_THROW(make_modal_exact_engine(s, run_of("rk4", 1e-3, 1)), std::invalid_argument);
    EXPECT_EQ(make_modal_engine(linear_net(), run_of("rk4", 1e-3, 1))->name(), "modal");
    EXPECT_EQ(make_modal_exact_engine(linear_net(), run_of("rk4", 1e-3, 1))->name(), "modal_exact");
}

}  // namespace
}  // namespace tramp
