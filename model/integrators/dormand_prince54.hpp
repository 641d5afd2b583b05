// dormand_prince54 — one trial step of Dormand and Prince's 5(4) pair with what an error-
// controlled integrator needs of it: the fifth-order solution, the scaled size of the embedded
// error estimate (fifth- minus fourth-order solution), and the pair's continuous extension (dense
// output) inside the step. Seven stages, the last at the solution itself, so an accepted step's
// last stage is the next step's first ("first same as last"): six force evaluations a step.
//
// Dense output: Hairer, Nørsett & Wanner I §II.6, the fourth-order extension of the pair. Written
// as y(t0 + θh) = (1 − c)·y0 + c·y1 + h·Σ w_i(θ)·k_i with c = θ²(3 − 2θ): the cubic Hermite
// interpolant through y0, y1 and their slopes k1, k7, plus θ²(1 − θ)²·h·Σ d_i·k_i, which raises it
// from third to fourth order (the Dense test measures the fifth-order local error).
#pragma once

#include "model/integrators/derivative.hpp"

#include <array>

namespace tramp {

class DormandPrince54 {
public:
    static constexpr int kStages = 7;

    // The stages restart at `y0` (its first stage is evaluated afresh by the next trial).
    void restart() { first_stage_current_ = false; }
    // The last trial was accepted: its last stage is the first of the next step.
    void accept() { accepted_ = true; }
    // One trial from y0 over h into y1; returns the error estimate's size: the largest over the
    // state's components of |error| / (tolerance·(1 + max(|y0|, |y1|))) in SI units (≤ 1 accepts).
    double trial(const ForceModel& model, double ball_inverse_mass, const State& y0, double h, double tolerance,
                 State& y1);
    // The state at y0's time + θ·h of the last trial (0 ≤ θ ≤ 1), into `out` (time untouched).
    void dense(const State& y0, const State& y1, double theta, State& out) const;
    // The dense output's weights at θ: c of y1 (1 − c of y0), w_i of h·k_i.
    struct DenseWeights {
        double c;
        std::array<double, kStages> w;
    };
    DenseWeights dense_weights(double theta) const;
    // Node i's position and the ball's at the weights' θ of the last trial (m).
    Vec3 dense_node(const State& y0, const State& y1, const DenseWeights& d, int node) const;
    Vec3 dense_ball(const State& y0, const State& y1, const DenseWeights& d) const;
    // Force evaluations since construction.
    long evaluations() const { return evaluations_; }

private:
    double error_size(const State& y0, const State& y1, double h, double tolerance);

    Forces forces_;
    std::array<Derivative, kStages> k_;
    State stage_;
    double h_ = 0;  // s, of the last trial
    bool first_stage_current_ = false, accepted_ = false;
    long evaluations_ = 0;
};

}  // namespace tramp
