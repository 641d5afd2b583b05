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

// The nonzero terms c_m·k_{j_m} of a sum over the stages.
struct Terms {
    std::array<double, kStages> c{};
    std::array<int, kStages> j{};
    int n = 0;
    void add(double coefficient, int stage) {
        if (coefficient != 0) c[n] = coefficient, j[n] = stage, ++n;
    }
};

// out = base + Σ_m c_m·rate(k_{j_m}) in one pass over the entries (Eigen fuses each case's sum);
// at most six terms, as every sum of the pair has.
template <class T, class Rate>
void combine(T& out, const T& base, const Terms& t, const std::array<Derivative, kStages>& k, Rate rate) {
    const auto& c = t.c;
    auto r = [&](int m) -> const T& { return rate(k[t.j[m]]); };
    switch (t.n) {
        case 0:
            out = base;
            break;
        case 1:
            out = base + c[0] * r(0);
            break;
        case 2:
            out = base + c[0] * r(0) + c[1] * r(1);
            break;
        case 3:
            out = base + c[0] * r(0) + c[1] * r(1) + c[2] * r(2);
            break;
        case 4:
            out = base + c[0] * r(0) + c[1] * r(1) + c[2] * r(2) + c[3] * r(3);
            break;
        case 5:
            out = base + c[0] * r(0) + c[1] * r(1) + c[2] * r(2) + c[3] * r(3) + c[4] * r(4);
            break;
        default:
            out = base + c[0] * r(0) + c[1] * r(1) + c[2] * r(2) + c[3] * r(3) + c[4] * r(4) + c[5] * r(5);
    }
}

// out = base + Σ_m c_m·k_{j_m}, every component of the state.
void add_terms(const State& base, const Terms& t, const std::array<Derivative, kStages>& k, State& out) {
    combine(
        out.position.x, base.position.x, t, k, [](const Derivative& d) -> auto& { return d.position_rate.x; });
    combine(
        out.position.y, base.position.y, t, k, [](const Derivative& d) -> auto& { return d.position_rate.y; });
    combine(
        out.position.z, base.position.z, t, k, [](const Derivative& d) -> auto& { return d.position_rate.z; });
    combine(
        out.velocity.x, base.velocity.x, t, k, [](const Derivative& d) -> auto& { return d.velocity_rate.x; });
    combine(
        out.velocity.y, base.velocity.y, t, k, [](const Derivative& d) -> auto& { return d.velocity_rate.y; });
    combine(
        out.velocity.z, base.velocity.z, t, k, [](const Derivative& d) -> auto& { return d.velocity_rate.z; });
    combine(
        out.ball_position, base.ball_position, t, k, [](const Derivative& d) -> auto& { return d.ball_position_rate; });
    combine(
        out.ball_velocity, base.ball_velocity, t, k, [](const Derivative& d) -> auto& { return d.ball_velocity_rate; });
}

// max |h·Σ_i e_i·rate(k_i)| / (1 + max(|a|, |b|)) over one component's entries (0 for none), in
// one pass: the error estimate over its scale, relative above 1 (m, m/s) and absolute below
// (e_2 = 0, the pair's second stage has no weight in it).
template <class A, class Rate>
double scaled_error(double h, const std::array<Derivative, kStages>& k, Rate rate, const A& a, const A& b) {
    if (a.size() == 0) return 0;
    const Weights& e = kError;
    const auto sum = e[0] * rate(k[0]).array() + e[2] * rate(k[2]).array() + e[3] * rate(k[3]).array() +
        e[4] * rate(k[4]).array() + e[5] * rate(k[5]).array() + e[6] * rate(k[6]).array();
    return (h * sum.abs() / (1 + a.array().abs().max(b.array().abs()))).maxCoeff();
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
        // stage = y0 + h·Σ_j a_ij·k_j.
        State& stage = i + 1 == kStages ? y1 : stage_;
        Terms terms;
        for (int j = 0; j < i; ++j) terms.add(h * kA[i][j], j);
        add_terms(y0, terms, k_, stage);
        evaluate_derivative(model, ball_inverse_mass, stage, forces_, k_[i]);
        ++evaluations_;
    }
    y1.time = y0.time + h;
    h_ = h;
    return error_size(y0, y1, h, tolerance);
}

double DormandPrince54::error_size(const State& y0, const State& y1, double h, double tolerance) {
    static_assert(kError[1] == 0);
    using D = const Derivative&;
    const double worst =
        std::max({scaled_error(
                      h, k_, [](D d) -> auto& { return d.position_rate.x; }, y0.position.x, y1.position.x),
                  scaled_error(
                      h, k_, [](D d) -> auto& { return d.position_rate.y; }, y0.position.y, y1.position.y),
                  scaled_error(
                      h, k_, [](D d) -> auto& { return d.position_rate.z; }, y0.position.z, y1.position.z),
                  scaled_error(
                      h, k_, [](D d) -> auto& { return d.velocity_rate.x; }, y0.velocity.x, y1.velocity.x),
                  scaled_error(
                      h, k_, [](D d) -> auto& { return d.velocity_rate.y; }, y0.velocity.y, y1.velocity.y),
                  scaled_error(
                      h, k_, [](D d) -> auto& { return d.velocity_rate.z; }, y0.velocity.z, y1.velocity.z),
                  scaled_error(
                      h, k_, [](D d) -> auto& { return d.ball_position_rate; }, y0.ball_position, y1.ball_position),
                  scaled_error(
                      h, k_, [](D d) -> auto& { return d.ball_velocity_rate; }, y0.ball_velocity, y1.ball_velocity)});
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

void DormandPrince54::dense(const State& y0, const State& /*y1*/, double theta, State& out) const {
    // (1 − c)·y0 + c·y1 + h·Σ w_i·k_i with y1 = y0 + h·Σ b_i·k_i (b the last row of a): one pass
    // over the state, y0 + h·Σ (c·b_i + w_i)·k_i.
    const DenseWeights d = dense_weights(theta);
    Terms terms;
    for (int i = 0; i < kStages; ++i) terms.add(h_ * (d.c * kA[kStages - 1][i] + d.w[i]), i);
    add_terms(y0, terms, k_, out);
}

Vec3 DormandPrince54::dense_node(const State& y0, const State& y1, const DenseWeights& d, int node) const {
    Vec3 x = (1 - d.c) * y0.position.at(node) + d.c * y1.position.at(node);
    for (int i = 0; i < kStages; ++i) x += h_ * d.w[i] * k_[i].position_rate.at(node);
    return x;
}

Vec3 DormandPrince54::dense_ball(const State& y0, const State& y1, const DenseWeights& d) const {
    Vec3 x = (1 - d.c) * y0.ball_position + d.c * y1.ball_position;
    for (int i = 0; i < kStages; ++i) x += h_ * d.w[i] * k_[i].ball_position_rate;
    return x;
}

}  // namespace tramp
