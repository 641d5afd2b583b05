// ForceModel's extension point: a term added beyond what the scene builds must be honoured by
// every path that evaluates forces, or refused by one that cannot (model/forces.hpp,
// model/row_sweep.hpp). And evaluate() keeps its scratch in the caller's Forces, so one model
// evaluated from two threads at once gives each thread the single-thread answer.
#include "model/forces.hpp"
#include "model/integrators/symplectic_euler.hpp"
#include "model/row_sweep.hpp"
#include "tests/support/test_scenes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <thread>

namespace tramp {
namespace {

// Linear air drag −b·U on every node: state-dependent, unknown to the row sweep.
class NodeDrag final : public ForceTerm {
public:
    explicit NodeDrag(double coefficient) : coefficient_(coefficient) {}
    std::string name() const override { return "drag"; }
    void accumulate(const State& state, Forces& forces) const override {
        forces.node.x -= coefficient_ * state.velocity.x;
        forces.node.y -= coefficient_ * state.velocity.y;
        forces.node.z -= coefficient_ * state.velocity.z;
    }

private:
    double coefficient_;  // N·s/m
};

// A net big enough that SymplecticEuler's automatic choice is the row sweep (kRowSweepNodes).
Scene big_scene() {
    Scene s = test::seed_scene(true);
    s.trampolines[0].n = 61;
    s.trampolines[0].spacing = 0.1;
    return s;
}

TEST(ForceTerms, AnAddedTermIsEvaluated) {
    const Scene s = test::seed_scene(false);
    ForceModel plain(s), dragged(s);
    dragged.add_term(std::make_unique<NodeDrag>(0.5));
    const State state = test::shaken_state(s, 3, 0.1);
    Forces a, b;
    plain.evaluate(state, a);
    dragged.evaluate(state, b);
    const int node = 3 + 7 * 3;  // a free node with a random velocity
    // The drag is added to a sum of link forces of about 10 N, so the difference of the two sums
    // carries that sum's round-off (~1e-15 N), far below 1e-12 N and far below the 0.04 N drag.
    EXPECT_NEAR(b.node.z[node] - a.node.z[node], -0.5 * state.velocity.z[node], 1e-12);
    ASSERT_GT(std::abs(state.velocity.z[node]), 0.01);
    EXPECT_FALSE(dragged.row_sweep_covers_every_term());
    EXPECT_TRUE(plain.row_sweep_covers_every_term());
}

TEST(ForceTerms, RowSweepRefusesATermItDoesNotRebuild) {
    const Scene s = big_scene();
    ForceModel model(s);
    model.add_term(std::make_unique<NodeDrag>(0.5));
    State state = initial_state(s);
    const State before = state;
    SymplecticEuler forced_sweep(SymplecticEuler::Passes::row_sweep);
    EXPECT_THROW(forced_sweep.step(model, model.ball_inverse_mass(), state, 1e-4), std::logic_error);
    EXPECT_TRUE((state.position.z == before.position.z).all());  // refused before moving anything
}

TEST(ForceTerms, AutomaticPassesHonourATermTheSweepDoesNotKnow) {
    const Scene s = big_scene();
    ASSERT_GE(s.total_nodes(), SymplecticEuler::kRowSweepNodes);
    ForceModel model(s);
    model.add_term(std::make_unique<NodeDrag>(0.5));
    State automatic = test::shaken_state(s, 9, 0.01), whole_net = automatic;
    SymplecticEuler chosen, passes(SymplecticEuler::Passes::whole_net);
    for (int k = 0; k < 20; ++k) {
        chosen.step(model, model.ball_inverse_mass(), automatic, 1e-4);
        passes.step(model, model.ball_inverse_mass(), whole_net, 1e-4);
    }
    // Bit for bit: automatic took the whole-net passes, drag included.
    EXPECT_TRUE((automatic.velocity.z == whole_net.velocity.z).all());
    // And the drag did act: without it the velocities differ.
    ForceModel undragged(s);
    State plain = test::shaken_state(s, 9, 0.01);
    SymplecticEuler plain_step;
    for (int k = 0; k < 20; ++k) plain_step.step(undragged, undragged.ball_inverse_mass(), plain, 1e-4);
    EXPECT_FALSE((plain.velocity.z == whole_net.velocity.z).all());
}

TEST(ForceTerms, TwoThreadsEvaluatingOneModelEachGetTheOneThreadForces) {
    const Scene s = big_scene();
    const ForceModel model(s);
    State a = test::shaken_state(s, 1, 0.05), b = test::shaken_state(s, 2, 0.05);
    Forces expected_a, expected_b;
    model.evaluate(a, expected_a);
    model.evaluate(b, expected_b);
    Forces got_a, got_b;
    // Many rounds, so overlapping evaluations would corrupt a shared scratch at least once.
    bool same = true;
    for (int round = 0; round < 50 && same; ++round) {
        std::thread first([&] { model.evaluate(a, got_a); });
        std::thread second([&] { model.evaluate(b, got_b); });
        first.join();
        second.join();
        same = (got_a.node.z == expected_a.node.z).all() && (got_b.node.z == expected_b.node.z).all() &&
            (got_a.node.x == expected_a.node.x).all() && (got_b.node.x == expected_b.node.x).all();
    }
    EXPECT_TRUE(same);
}

}  // namespace
}  // namespace tramp
