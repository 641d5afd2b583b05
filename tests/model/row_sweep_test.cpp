// The row sweep (model/row_sweep.hpp) must be ForceModel::evaluate delivered row by row, and the
// symplectic Euler step built on it must be the spec's step (every force from the state at t,
// then every velocity, then every position): both are compared value for value (==, so −0 and
// +0 are equal, the one difference the sweep allows) on scenes with everything that changes the
// arithmetic: several rotated nets, rest length, a net without links, the ball in contact.
#include "model/row_sweep.hpp"

#include "model/forces.hpp"
#include "model/integrators/integrator.hpp"
#include "model/integrators/symplectic_euler.hpp"
#include "model/model_engine.hpp"
#include "tests/support/test_scenes.hpp"

#include <gtest/gtest.h>

namespace tramp {
namespace {

Scene mixed_scene() {
    Scene s;
    TrampolineSpec pressed;  // the ball is pushed into this one
    pressed.n = 11;
    pressed.spacing = 0.5;
    TrampolineSpec tilted;
    tilted.n = 6;
    tilted.theta_x = 0.6;
    tilted.rest_length = 0.8;
    tilted.translation = Vec3(0, 1.5, -2);
    TrampolineSpec slack;  // no link force at all: gravity and contact only
    slack.n = 4;
    slack.stiffness = 0;
    slack.damping = 0;
    slack.translation = Vec3(0.3, -0.2, -0.5);
    s.trampolines = {pressed, tilted, slack};
    BallSpec ball;  // falls onto the first net at 1 m/s from 1 cm above it
    ball.radius = 1.2;
    ball.position = Vec3(0.1, -0.05, 1.21);
    ball.velocity = Vec3(0, 0, -1);
    s.ball = ball;
    return s;
}

// Copies of every delivered row, without changing the state.
struct RowRecorder final : RowForceConsumer {
    mutable NodeArrays force;  // one thread: the net is far below the threaded size
    mutable std::vector<int> first_nodes;
    void consume_row(State&, int first, int count, const double* fx, const double* fy,
                     const double* fz) const override {
        first_nodes.push_back(first);
        for (int i = 0; i < count; ++i) force.set(first + i, Vec3(fx[i], fy[i], fz[i]));
    }
};

void expect_same_arrays(const NodeArrays& a, const NodeArrays& b, const char* what) {
    ASSERT_EQ(a.size(), b.size());
    for (int i = 0; i < a.size(); ++i) ASSERT_TRUE(a.at(i) == b.at(i)) << what << " differs at node " << i;
}

TEST(RowSweep, DeliversEvaluateRowByRowInNodeOrder) {
    const Scene s = mixed_scene();
    const ForceModel model(s);
    State state = test::shaken_state(s, 5, 0.2);
    state.ball_position = s.ball->position - Vec3(0, 0, 0.3);
    Forces expected;
    model.evaluate(state, expected);
    ASSERT_GT(expected.contact_nodes, 3);  // the comparison does cover contact

    RowSweep sweep;
    RowRecorder recorder;
    recorder.force.resize(s.total_nodes());
    sweep.run(model, state, recorder);
    expect_same_arrays(recorder.force, expected.node, "node force");
    EXPECT_TRUE(sweep.ball_force() == expected.ball);
    EXPECT_EQ(sweep.contacts().contact_nodes, expected.contact_nodes);
    EXPECT_EQ(sweep.contacts().first_trampoline, expected.first_trampoline);
    ASSERT_FALSE(recorder.first_nodes.empty());
    for (std::size_t r = 1; r < recorder.first_nodes.size(); ++r)
        EXPECT_LT(recorder.first_nodes[r - 1], recorder.first_nodes[r]);
    EXPECT_EQ(int(recorder.first_nodes.size()), 11 + 6 + 4);
}

// The spec's step written out with whole-net passes.
void reference_step(const ForceModel& model, double ball_inverse_mass, State& s, double dt) {
    Forces f;
    model.evaluate(s, f);
    s.velocity.x += dt * f.node.x * model.inverse_mass();
    s.velocity.y += dt * f.node.y * model.inverse_mass();
    s.velocity.z += dt * f.node.z * model.inverse_mass();
    s.position.x += dt * s.velocity.x;
    s.position.y += dt * s.velocity.y;
    s.position.z += dt * s.velocity.z;
    s.ball_velocity += dt * ball_inverse_mass * f.ball;
    s.ball_position += dt * s.ball_velocity;
    s.time += dt;
}

using Passes = SymplecticEuler::Passes;

TEST(RowSweep, SymplecticEulerStepIsTheSpecStepExactly) {
    for (const Passes passes : {Passes::row_sweep, Passes::whole_net}) {
        SCOPED_TRACE(passes == Passes::row_sweep ? "row sweep" : "whole-net passes");
        // 3000 steps of 1e-4 s (ω_c·dt = 0.1 for the contact): the ball lands, sinks in and comes
        // back up, so the contact set changes and the drift bounds carried from sweep to sweep are
        // used throughout.
        const Scene s = mixed_scene();
        const ForceModel model(s);
        State fused = initial_state(s), reference = initial_state(s);
        fused.ball_velocity = reference.ball_velocity = s.ball->velocity;
        auto scheme = std::make_unique<SymplecticEuler>(passes);
        int steps_in_contact = 0;
        for (int k = 0; k < 3000; ++k) {
            scheme->step(model, model.ball_inverse_mass(), fused, 1e-4);
            reference_step(model, model.ball_inverse_mass(), reference, 1e-4);
            Forces contacts;
            model.count_contacts(reference, contacts);
            steps_in_contact += contacts.contact_nodes > 0;
        }
        EXPECT_GT(steps_in_contact, 300);
        EXPECT_LT(steps_in_contact, 3000);
        expect_same_arrays(fused.position, reference.position, "position");
        expect_same_arrays(fused.velocity, reference.velocity, "velocity");
        EXPECT_TRUE(fused.ball_position == reference.ball_position);
    }
}

// mixed_scene with a ball of radius 0.6 m falling at `speed` (m/s) from `height` (m) onto the
// first net, and one node of that net dragged 1.6 m from its grid place to right under the ball.
struct BallOverDraggedNode {
    Scene scene = mixed_scene();
    State start;
    BallOverDraggedNode(double height, double speed) {
        scene.ball->radius = 0.6;
        scene.ball->position = Vec3(0.1, -0.05, height);
        scene.ball->velocity = Vec3(0, 0, -speed);
        start = initial_state(scene);
        const int dragged = 9 + 11 * 5;  // flat at (2, 0, 0)
        start.position.set(dragged, Vec3(0.4, -0.05, 0));
        start.ball_velocity = scene.ball->velocity;
    }
};

TEST(RowSweep, ABallArrivingFromFarIsSeenOnItsFirstStepInReach) {
    // Far from a net's slab the sweep folds only the nets' normal range; it must complete the
    // bounds the step the ball comes within reach, even when the ball crosses more than the
    // look-ahead (a diameter) in one step. 5 m/s crosses 5 mm per step; 3000 m/s, 3 m. One node
    // of the first net starts 1.6 m from its grid place, right under the ball: a window that
    // left out in-plane drift would not reach it.
    for (const double speed : {5.0, 3000.0}) {
        const BallOverDraggedNode drop(6.0, speed);
        const ForceModel model(drop.scene);
        State fused = drop.start;
        State reference = fused;
        auto scheme = std::make_unique<SymplecticEuler>(Passes::row_sweep);
        int steps_in_contact = 0;
        const int steps = speed > 100 ? 5 : 1400;
        for (int k = 0; k < steps && steps_in_contact == 0; ++k) {
            scheme->step(model, model.ball_inverse_mass(), fused, 1e-3);
            reference_step(model, model.ball_inverse_mass(), reference, 1e-3);
            Forces contacts;
            model.count_contacts(reference, contacts);
            steps_in_contact += contacts.contact_nodes > 0;
            ASSERT_TRUE(fused.ball_velocity == reference.ball_velocity) << "speed " << speed << ", step " << k;
        }
        EXPECT_EQ(steps_in_contact, 1) << "speed " << speed;  // the loop ran until the first contact
        scheme->step(model, model.ball_inverse_mass(), fused, 1e-3);  // the step that sees it
        reference_step(model, model.ball_inverse_mass(), reference, 1e-3);
        EXPECT_TRUE(fused.ball_velocity == reference.ball_velocity) << "speed " << speed;
        expect_same_arrays(fused.velocity, reference.velocity, "velocity");
        if (speed > 100) {  // arrived within one step: the dragged node is the one it lands on
            Forces found;
            model.count_contacts(reference, found);
            EXPECT_GT(found.contact_nodes, 0);
        }
    }
}

TEST(RowSweep, ANodeMovedFromOutsideIsFoundAfterReset) {
    // The sweep keeps drift bounds of the positions it left; a node moved by anyone else makes
    // them wrong until reset() drops them. Without them the window could miss this node.
    Scene s = test::seed_scene(true);
    s.ball->release_time = 1e9;  // held 7 m up: the flat net is far out of reach
    const ForceModel model(s);
    State state = initial_state(s);
    auto scheme = std::make_unique<SymplecticEuler>(Passes::row_sweep);
    scheme->step(model, 0.0, state, 1e-3);
    const int centre = 3 + 7 * 3;
    state.position.set(centre, s.ball->position + Vec3(0, 0, -1.5));  // inside the ball
    scheme->reset();
    State reference = state;
    scheme->step(model, 0.0, state, 1e-3);
    reference_step(model, 0.0, reference, 1e-3);
    expect_same_arrays(state.velocity, reference.velocity, "velocity");
    // The push, 1e5 N/m · 0.5 m on 0.1 kg for 1 ms, is most of the change.
    EXPECT_LT(state.velocity.at(centre).z(), -0.9 * 1e5 * 0.5 / 0.1 * 1e-3);
}

TEST(RowSweep, OneAndTwoThreadsGiveTheSameNet) {
    // 151² nodes: above the 20 000 at which a second thread is used, so the two slices meet at
    // row 75, where the links across are computed before either side moves.
    Scene s = test::seed_scene(true);
    s.trampolines[0].n = 151;
    s.trampolines[0].spacing = 6.0 / 150;
    s.ball->position = Vec3(0.01, 0.02, s.ball->radius - 0.05);  // held, pressed in 5 cm
    s.ball->release_time = 1e9;
    RunSettings one = test::run_with_dt(1e-4), two = one;
    two.threads = 2;
    ModelEngine single(s, one), pair(s, two);
    int steps_in_contact = 0;
    for (int k = 0; k < 50; ++k) {
        single.step();
        pair.step();
        steps_in_contact += single.contacts().nodes > 0;
    }
    EXPECT_GT(steps_in_contact, 5);
    expect_same_arrays(single.state().position, pair.state().position, "position");
    EXPECT_TRUE(single.state().ball_position == pair.state().ball_position);
}

// Two steps per pass (RowSweep::run_two_steps) against the spec's step twice: the second step's
// pushes are found row by row, so a missed or extra contact node, or a push summed in another
// order, changes the ball's bits at once and the net's within a step.
TEST(RowSweep, TwoStepPassIsTwoSpecStepsExactly) {
    // The scene and steps of SymplecticEulerStepIsTheSpecStepExactly: landing, sinking in and
    // coming back up on several rotated nets, with rest length and a net without links; an odd
    // step count ends on a single step.
    const Scene s = mixed_scene();
    const ForceModel model(s);
    State fused = initial_state(s), reference = initial_state(s);
    fused.ball_velocity = reference.ball_velocity = s.ball->velocity;
    SymplecticEuler scheme(Passes::row_sweep);
    int steps_in_contact = 0;
    for (int k = 0; k < 1500; ++k) {
        scheme.advance(model, model.ball_inverse_mass(), fused, 1e-4, k == 0 ? 1 : 2);
        for (int j = 0; j < (k == 0 ? 1 : 2); ++j) {
            reference_step(model, model.ball_inverse_mass(), reference, 1e-4);
            Forces contacts;
            model.count_contacts(reference, contacts);
            steps_in_contact += contacts.contact_nodes > 0;
        }
        ASSERT_TRUE(fused.ball_velocity == reference.ball_velocity) << "pass " << k;
    }
    EXPECT_GT(steps_in_contact, 300);
    EXPECT_LT(steps_in_contact, 2999);
    expect_same_arrays(fused.position, reference.position, "position");
    expect_same_arrays(fused.velocity, reference.velocity, "velocity");
    EXPECT_TRUE(fused.ball_position == reference.ball_position);
    EXPECT_EQ(fused.time, reference.time);
}

TEST(RowSweep, TwoStepPassFindsAFarDriftedNodeBetweenItsSteps) {
    // The second step's pushes are searched row by row with each row's own drift bounds. One node
    // of the first net starts 1.6 m from its grid place, right under the ball, which arrives
    // between the two steps of the first pass at 3000 m/s (3 m a step, from 2.7 m above the
    // net: too far for in-plane bounds to be folded): a row range that left out the row's
    // in-plane drift would miss it.
    const BallOverDraggedNode drop(3.3, 3000);
    const ForceModel model(drop.scene);
    State fused = drop.start;
    State reference = fused;
    SymplecticEuler scheme(Passes::row_sweep);
    std::vector<int> contact_between;  // nodes in contact between the steps of each pass
    for (int k = 0; k < 3; ++k) {
        scheme.advance(model, model.ball_inverse_mass(), fused, 1e-3, 2);
        reference_step(model, model.ball_inverse_mass(), reference, 1e-3);
        Forces between;
        model.count_contacts(reference, between);
        contact_between.push_back(between.contact_nodes);
        reference_step(model, model.ball_inverse_mass(), reference, 1e-3);
        ASSERT_TRUE(fused.ball_velocity == reference.ball_velocity) << "pass " << k;
        expect_same_arrays(fused.velocity, reference.velocity, "velocity");
    }
    EXPECT_GT(contact_between[0], 0);
}

// A net big enough for slices (kThreadedNodes), of n rows not a multiple of the slice count, with
// the ball's contact disk across the slice border (row n / 2 lies at y ≈ 0).
Scene sliced_net(int n, Vec3 ball_position, Vec3 ball_velocity) {
    Scene s = test::seed_scene(true);
    s.trampolines[0].n = n;
    s.trampolines[0].spacing = 6.0 / (n - 1);
    s.trampolines[0].rest_length = 0.01;  // the general link law, not only the zero-length one
    s.ball->radius = 0.5;
    s.ball->contact_stiffness = 1e3;  // N/m: soft enough that the nodes stay in contact for a while
    s.ball->position = ball_position;
    s.ball->velocity = ball_velocity;
    return s;
}

TEST(RowSweep, TwoStepPassOnSlicesIsOneThreadSingleSteps) {
    // The ball held pressed 5 cm in across the border (the tramp bench scene); falling onto the
    // border at 3 m/s, from two heights a step's fall (0.3 mm) apart, so that contact begins on
    // the first step of a pass once and on the second once; far above (only normal bounds
    // folded). n = 151 on 2 and 3 threads: one slice per thread, one and two borders; n = 301: four
    // slices (RowSweep::kRowsPerSlice) taken by 2 or 3 threads as they come free.
    struct Case {
        const char* name;
        Vec3 position, velocity;
        bool released;
    };
    const Case cases[] = {{"pressed in", Vec3(0.01, 0.02, 0.45), Vec3::Zero(), false},
                          {"falling", Vec3(0.03, -0.01, 0.503), Vec3(0, 0.2, -3), true},
                          {"falling a step later", Vec3(0.03, -0.01, 0.5033), Vec3(0, 0.2, -3), true},
                          {"far above", Vec3(0, 0, 5), Vec3::Zero(), false}};
    for (const int n : {151, 301})
        for (const Case& c : cases)
            for (const int threads : {2, 3}) {
                if (n == 301 && c.position.z() > 1) continue;  // the far ball's rows are the same at any size
                SCOPED_TRACE(std::string(c.name) + ", n = " + std::to_string(n) + ", " + std::to_string(threads) +
                             " threads");
                const Scene s = sliced_net(n, c.position, c.velocity);
                const ForceModel one(s), many(s, threads);
                const double ball_inverse_mass = c.released ? one.ball_inverse_mass() : 0.0;
                State single = test::shaken_state(s, 7, 1e-3), fused = single, reference = single;
                single.ball_velocity = fused.ball_velocity = reference.ball_velocity =
                    c.released ? c.velocity : Vec3::Zero();
                SymplecticEuler single_steps(Passes::row_sweep), two_step_passes(Passes::row_sweep);
                int steps_in_contact = 0;
                const int passes = 60;  // 120 steps of 1e-4 s: the falling ball lands and leaves
                for (int k = 0; k < passes; ++k) {
                    two_step_passes.advance(many, ball_inverse_mass, fused, 1e-4, 2);
                    for (int j = 0; j < 2; ++j) {
                        single_steps.step(one, ball_inverse_mass, single, 1e-4);
                        if (k < 10) reference_step(one, ball_inverse_mass, reference, 1e-4);
                        Forces contacts;
                        one.count_contacts(single, contacts);
                        steps_in_contact += contacts.contact_nodes > 0;
                    }
                    ASSERT_TRUE(fused.ball_velocity == single.ball_velocity) << "pass " << k;
                    if (k == 9) expect_same_arrays(single.velocity, reference.velocity, "velocity, single steps");
                }
                if (c.position.z() < 1) {
                    EXPECT_GT(steps_in_contact, 100);
                } else {
                    EXPECT_EQ(steps_in_contact, 0);
                }
                expect_same_arrays(fused.position, single.position, "position");
                expect_same_arrays(fused.velocity, single.velocity, "velocity");
                EXPECT_TRUE(fused.ball_position == single.ball_position);
            }
}

}  // namespace
}  // namespace tramp
