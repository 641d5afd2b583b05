// Which code paths engine `model` takes on a case (runs/model_paths.hpp), by the model's own
// thresholds, and the factory's model honouring RunSettings::threads: a big net gets the threads,
// with the same bits as on one.
#include "runs/model_paths.hpp"

#include "model/forces.hpp"
#include "model/integrators/symplectic_euler.hpp"
#include "model/model_engine.hpp"
#include "runs/engine_factory.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace tramp {
namespace {

// One net of n × n nodes with the seed ball.
Scene net_of(int n) {
    Scene s;
    TrampolineSpec t;
    t.n = n;
    s.trampolines.push_back(t);
    s.ball = BallSpec{};
    return s;
}

RunSettings run_on(const std::string& integrator, int threads = 1) {
    RunSettings run;
    run.integrator = integrator;
    run.threads = threads;
    return run;
}

// The smallest n whose n × n net has at least `nodes` nodes.
int side_for(int nodes) { return static_cast<int>(std::ceil(std::sqrt(static_cast<double>(nodes)))); }

TEST(ModelPaths, TheRowSweepRunsOnSymplecticEulerFromTheModelsNodeCount) {
    const int n = side_for(SymplecticEuler::kRowSweepNodes);
    ASSERT_LT((n - 1) * (n - 1), SymplecticEuler::kRowSweepNodes);
    EXPECT_TRUE(model_sweeps_rows(net_of(n), run_on("symplectic_euler")));
    EXPECT_FALSE(model_sweeps_rows(net_of(n - 1), run_on("symplectic_euler")));
    EXPECT_FALSE(model_sweeps_rows(net_of(n), run_on("rk4"))) << "the sweep is symplectic_euler's";
    EXPECT_FALSE(model_sweeps_rows(net_of(7), run_on("symplectic_euler")));
    // The rule counts every node of the scene: two nets of n − 1 together reach it.
    Scene two = net_of(n - 1);
    two.trampolines.push_back(two.trampolines[0]);
    two.trampolines[1].translation.z() = -10;
    EXPECT_TRUE(model_sweeps_rows(two, run_on("symplectic_euler")));
}

TEST(ModelPaths, ThreadsGoToNetsOfTheModelsThreadedSize) {
    const int n = side_for(kThreadedNodes);
    EXPECT_EQ(model_net_threads(net_of(n), run_on("symplectic_euler", 2)), 2);
    EXPECT_EQ(model_net_threads(net_of(n), run_on("rk4", 2)), 2) << "the link term splits the net too";
    EXPECT_EQ(model_net_threads(net_of(n - 1), run_on("symplectic_euler", 2)), 1);
    EXPECT_EQ(model_net_threads(net_of(n), run_on("symplectic_euler", 1)), 1);
    Scene mixed = net_of(7);
    mixed.trampolines.push_back(net_of(n).trampolines[0]);
    mixed.trampolines[1].translation.z() = -10;
    EXPECT_EQ(model_net_threads(mixed, run_on("symplectic_euler", 2)), 2) << "one big net is enough";
}

// The engine the factory builds keeps the case's threads, and two threads give one thread's bits,
// with the ball pressed 5 cm into the net so that contact is in the steps compared.
TEST(ModelPaths, TheFactorysModelHonoursRunSettingsThreads) {
    Scene scene = net_of(side_for(kThreadedNodes));
    scene.ball->position.z() = scene.ball->radius - 0.05;
    RunSettings run = run_on("symplectic_euler", 1);
    run.dt = 5e-4;  // the stability estimate of this net with the ball on it is 9.9e-4 s
    auto one = make_engine("model", scene, run);
    run.threads = 2;
    auto two = make_engine("model", scene, run);
    const auto* model = dynamic_cast<const ModelEngine*>(two.get());
    ASSERT_NE(model, nullptr);
    EXPECT_EQ(model->force_model().threads(), 2);
    EXPECT_EQ(model->force_model().threads_for(scene.total_nodes()), 2);
    for (int i = 0; i < 5; ++i) one->step(), two->step();
    const State& a = one->state();
    const State& b = two->state();
    for (int i = 0; i < scene.total_nodes(); ++i) ASSERT_EQ(a.position.at(i), b.position.at(i)) << "node " << i;
    EXPECT_EQ(a.ball_position, b.ball_position);
}

}  // namespace
}  // namespace tramp
