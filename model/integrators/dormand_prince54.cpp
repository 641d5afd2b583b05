#include "model/integrators/dormand_prince54.hpp"

#include <algorithm>
#include <cmath>

namespace tramp {

namespace {

constexpr int kStages = DormandPrince54::kStages;
using Weights = std::array<double, kStages>;

// Dormand & Prince (1980): a[i][j] for j < i; the last row is the fifth-order weights b, so the
// last stage is evaluated at the solution.
constexpr double kA[kStages][kStages] = {
    {},
    {1.0 / 5},
    {3.0 / 40, 9.0 / 40},
    {44.0 / 45, -56.0 / 15, 32.0 / 9},
    {19372.0 / 6561, -25360.0 / 2187, 64448.0 / 6561, -212.0 / 729},
    {9017.0 / 3168, -355.0 / 33, 46732.0 / 5247, 49.0 / 176, -5103.0 / 18656},
    {35.0 / 384, 0, 500.0 / 1113, 125.0 / 192, -2187.0 / 6784, 11.0 / 84},
};
// b − b̂: the fifth-order weights less the embedded fourth-order ones.
constexpr Weights kError = {71.0 / 57600, 0, -71.0 / 16695, 71.0 / 1920, -17253.0 / 339200, 22.0 / 525, -1.0 / 40};
// The dense output's d_i (Hairer, Nørsett & Wanner I, §II.6).
constexpr Weights kDense = {-12715105075.0 / 11282082432,  0,
                            87487479700.0 / 32700410799,   -10690763975.0 / 1880347072,
                            701980252875.0 / 199316789632, -1453857185.0 / 822651844,
                            69997945.0 / 29380423};

// out's component `get` = Σ_j w_j·k_j's (one pass per nonzero weight).
template <class Get>
void sum_component(const std::array<Derivative, kStages>& k, const Weights& w, Get get, Derivative& out) {
    auto& sum = get(out);
    sum = w[0] * get(k[0]);
    for (int j = 1; j < kStages; ++j)
        if (w[j] != 0) sum += w[j] * get(k[j]);
}

void sum_stages(const std::array<Derivative, kStages>& k, const Weights& w, Derivative& out) {
    sum_component(
        k, w, [](auto& d) -> auto& { return d.position_rate.x; }, out);
    sum_component(
        k, w, [](auto& d) -> auto& { return d.position_rate.y; }, out);
    sum_component(
        k, w, [](auto& d) -> auto& { return d.position_rate.z; }, out);
    sum_component(
        k, w, [](auto& d) -> auto& { return d.velocity_rate.x; }, out);
    sum_component(
        k, w, [](auto& d) -> auto& { return d.velocity_rate.y; }, out);
    sum_component(
        k, w, [](auto& d) -> auto& { return d.velocity_rate.z; }, out);
    sum_component(
        k, w, [](auto& d) -> auto& { return d.ball_position_rate; }, out);
    sum_component(
        k, w, [](auto& d) -> auto& { return d.ball_velocity_rate; }, out);
}

// max |h·r| / (1 + max(|a|, |b|)) over one component's entries (0 for none): the error estimate
// h·Σ e_i·k_i over its scale, relative above 1 (m, m/s) and absolute below.
template <class R, class A>
double scaled_max(double h, const R& rate, const A& a, const A& b) {
    if (rate.size() == 0) return 0;
    return (h * rate.array().abs() / (1 + a.array().abs().max(b.array().abs()))).maxCoeff();
}

double scaled_max(double h, const NodeArrays& rate, const NodeArrays& a, const NodeArrays& b) {
    return std::max(
        {scaled_max(h, rate.x, a.x, b.x), scaled_max(h, rate.y, a.y, b.y), scaled_max(h, rate.z, a.z, b.z)});
}

}  // namespace

double DormandPrince54::trial(const ForceModel& model, double ball_inverse_mass, const State& y0, double h,
                              double tolerance, State& y1) {
    if (accepted_) std::swap(k_[0], k_[kStages - 1]), accepted_ = false, first_stage_current_ = true;
    if (!first_stage_current_) {
        evaluate_derivative(model, ball_inverse_mass, y0, forces_, k_[0]);
        ++evaluations_;
        first_stage_current_ = true;
    }
    for (int i = 1; i < kStages; ++i) {
        // stage = y0 + h·Σ_j a_ij·k_j, one term at a time (add_scaled may write over its base).
        State& stage = i + 1 == kStages ? y1 : stage_;
        add_scaled(y0, k_[0], h * kA[i][0], stage);
        for (int j = 1; j < i; ++j)
            if (kA[i][j] != 0) add_scaled(stage, k_[j], h * kA[i][j], stage);
        evaluate_derivative(model, ball_inverse_mass, stage, forces_, k_[i]);
        ++evaluations_;
    }
    y1.time = y0.time + h;
    h_ = h;
    return error_size(y0, y1, h, tolerance);
}

double DormandPrince54::error_size(const State& y0, const State& y1, double h, double tolerance) {
    sum_stages(k_, kError, rate_);
    const double worst = std::max({scaled_max(h, rate_.position_rate, y0.position, y1.position),
                                   scaled_max(h, rate_.velocity_rate, y0.velocity, y1.velocity),
                                   scaled_max(h, rate_.ball_position_rate, y0.ball_position, y1.ball_position),
                                   scaled_max(h, rate_.ball_velocity_rate, y0.ball_velocity, y1.ball_velocity)});
    return worst / tolerance;
}

DormandPrince54::DenseWeights DormandPrince54::dense_weights(double theta) const {
    const double a = theta, b = 1 - theta;
    DenseWeights d{a * a * (3 - 2 * a), {}};
    for (int i = 0; i < kStages; ++i) d.w[i] = a * a * b * b * kDense[i];
    d.w[0] += a * b * b;  // the Hermite interpolant's slope terms
    d.w[kStages - 1] -= a * a * b;
    return d;
}

void DormandPrince54::dense(const State& y0, const State& y1, double theta, State& out) const {
    const DenseWeights d = dense_weights(theta);
    Derivative& rate = rate_;
    sum_stages(k_, d.w, rate);
    const auto blend = [&](const NodeArrays& a, const NodeArrays& b, const NodeArrays& r, NodeArrays& o) {
        o.x = (1 - d.c) * a.x + d.c * b.x + h_ * r.x;
        o.y = (1 - d.c) * a.y + d.c * b.y + h_ * r.y;
        o.z = (1 - d.c) * a.z + d.c * b.z + h_ * r.z;
    };
    blend(y0.position, y1.position, rate.position_rate, out.position);
    blend(y0.velocity, y1.velocity, rate.velocity_rate, out.velocity);
    out.ball_position = (1 - d.c) * y0.ball_position + d.c * y1.ball_position + h_ * rate.ball_position_rate;
    out.ball_velocity = (1 - d.c) * y0.ball_velocity + d.c * y1.ball_velocity + h_ * rate.ball_velocity_rate;
}

Vec3 DormandPrince54::dense_node(const State& y0, const State& y1, double theta, int node) const {
    const DenseWeights d = dense_weights(theta);
    Vec3 x = (1 - d.c) * y0.position.at(node) + d.c * y1.position.at(node);
    for (int i = 0; i < kStages; ++i) x += h_ * d.w[i] * k_[i].position_rate.at(node);
    return x;
}

Vec3 DormandPrince54::dense_ball(const State& y0, const State& y1, double theta) const {
    const DenseWeights d = dense_weights(theta);
    Vec3 x = (1 - d.c) * y0.ball_position + d.c * y1.ball_position;
    for (int i = 0; i < kStages; ++i) x += h_ * d.w[i] * k_[i].ball_position_rate;
    return x;
}

}  // namespace tramp
