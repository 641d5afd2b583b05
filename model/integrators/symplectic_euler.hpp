// symplectic_euler — the seed's scheme (docs/physics.md): every force from the state at t, then every free
// velocity U += dt·F/m, then every position X += dt·U with the new velocity.
// Order 1.
//
// Stability, from the amplification matrix on a damped mode x'' + 2γ·x' + ω²·x = 0 (h = dt):
//   v' = (1 − 2γh)·v − ω²h·x,  x' = x + h·v'   →   A = [[1 − ω²h², h(1 − 2γh)], [−ω²h, 1 − 2γh]],
//   det A = 1 − 2γh, tr A = 2 − ω²h² − 2γh. Both eigenvalues lie in the unit disk (Jury) iff
//   |det A| < 1 and |tr A| < 1 + det A, that is  ω²·h² + 2·(2γ)·h < 4  (ω·h < 2 without dashpots;
//   2γ·h < 2 without springs). The condition grows with ω² and 2γ, so on the scene's box of modes
//   the worst is its corner: dt < 4/(Γ + √(Γ² + 4Ω²)) (leapfrog_dt), with Ω² links and contact.
//   Modes of negative stiffness (compressed links) grow in the continuous system too; no dt helps.
//
// Two ways to run the same arithmetic (the same bits): whole-net passes, ForceModel::evaluate then
// one update loop per axis; or a row sweep (row_sweep.hpp) that updates each row as soon as its
// forces are complete, which is allowed because a row's forces come from rows that have not
// moved yet. The passes touch about 150 bytes per node; past a few thousand nodes they outgrow
// the core's L2 and the sweep, which reads the net once, wins (force_kernel_benchmark: at n = 51
// both give 2.3e8 node-steps/s; at n = 71 the passes 2.0e8 and the sweep 2.6e8; at n = 7 the
// passes 1.1e8 and the sweep, on rows too short to vectorise, 0.9e8).
#pragma once

#include "model/integrators/integrator.hpp"
#include "model/row_sweep.hpp"

namespace tramp {

class SymplecticEuler final : public Integrator {
public:
    enum class Passes { automatic, whole_net, row_sweep };
    static constexpr int kRowSweepNodes = 3000;  // automatic: the sweep from this many nodes
    // Whether automatic passes sweep rows on a model of `node_count` nodes (when the sweep knows
    // every term, as it knows every term a scene builds).
    static constexpr bool sweeps_rows(int node_count) { return node_count >= kRowSweepNodes; }
    // advance: two steps per pass from this many nodes, where the state (64 bytes a node) outgrows
    // a core's 1 MB L2 and each pass streams it from further out. Below it the net stays in L2
    // and the pass's second cursor costs more than it saves (force_kernel_benchmark
    // SymplecticEulerPasses at n = 101: 2.7e8 node-steps/s one step per pass, 2.5e8 two).
    static constexpr int kTwoStepNodes = kThreadedNodes;
    explicit SymplecticEuler(Passes passes = Passes::automatic) : passes_(passes) {}

    std::string name() const override { return "symplectic_euler"; }
    int order() const override { return 1; }
    void step(const ForceModel& model, double ball_inverse_mass, State& state, double dt) override;
    // `steps` steps, the same bits as as many step() calls; where the row sweep runs, from
    // kTwoStepNodes (at any size with Passes::row_sweep), two at a time in one pass over the net (RowSweep::run_two_steps), possible
    // because nobody looks at the state between them: for runs that observe only the end (tramp
    // bench).
    void advance(const ForceModel& model, double ball_inverse_mass, State& state, double dt, long steps);
    void reset() override { sweep_.forget_drift_bounds(); }
    Eigen::Matrix2d amplification(const DampedMode& mode, double dt) const override;
    double stable_dt(const ModeBounds& bounds) const override { return leapfrog_dt(bounds.omega2(), bounds.damping); }

private:
    struct RowUpdate final : StepConsumer {
        const ForceModel* model = nullptr;
        double dt = 0;  // s
        double ball_inverse_mass = 0;  // 1/kg
        void consume_row(State& state, int first_node, int count, const double* fx, const double* fy,
                         const double* fz) const override;
        void consume_ball(State& state, const Vec3& ball_force) const override;
    };
    bool uses_row_sweep(const ForceModel& model) const;
    Passes passes_;
    RowSweep sweep_;
    Forces forces_;  // of the whole-net passes
};

}  // namespace tramp
