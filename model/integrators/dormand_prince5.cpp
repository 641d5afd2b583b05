#include "model/integrators/dormand_prince5.hpp"

#include "model/integrators/polynomial_stability.hpp"

namespace tramp {

namespace {

// Dormand & Prince (1980), the 5th-order weights b; a[i][j] for j < i.
constexpr double kA[DormandPrince5::kStages][DormandPrince5::kStages] = {
    {},
    {1.0 / 5},
    {3.0 / 40, 9.0 / 40},
    {44.0 / 45, -56.0 / 15, 32.0 / 9},
    {19372.0 / 6561, -25360.0 / 2187, 64448.0 / 6561, -212.0 / 729},
    {9017.0 / 3168, -355.0 / 33, 46732.0 / 5247, 49.0 / 176, -5103.0 / 18656},
};
constexpr double kB[DormandPrince5::kStages] = {35.0 / 384, 0, 500.0 / 1113, 125.0 / 192, -2187.0 / 6784, 11.0 / 84};

const Eigen::VectorXd& coefficients() {
    static const Eigen::VectorXd c = DormandPrince5::stability_coefficients();
    return c;
}

}  // namespace

Eigen::VectorXd DormandPrince5::stability_coefficients() {
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(kStages, kStages);
    for (int i = 0; i < kStages; ++i)
        for (int j = 0; j < i; ++j) a(i, j) = kA[i][j];
    const Eigen::VectorXd b = Eigen::Map<const Eigen::VectorXd>(kB, kStages);
    Eigen::VectorXd c(kStages + 1), power = Eigen::VectorXd::Ones(kStages);
    c[0] = 1;
    for (int k = 1; k <= kStages; ++k, power = a * power) c[k] = b.dot(power);
    return c;
}

Eigen::Matrix2d DormandPrince5::amplification(const DampedMode& mode, double h) const {
    return polynomial_amplification(mode, h, coefficients());
}

double DormandPrince5::stable_dt(const ModeBounds& bounds) const {
    const Eigen::VectorXd& c = coefficients();
    auto factor = [&c](std::complex<double> z) {
        std::complex<double> r = c[c.size() - 1];
        for (Eigen::Index k = c.size() - 2; k >= 0; --k) r = c[k] + z * r;
        return r;
    };
    // A little past the region's extents, 1.00 (imaginary axis) and 3.31 (real axis).
    return polynomial_stable_dt(bounds, factor, 1.05, 3.4);
}

void DormandPrince5::step(const ForceModel& model, double ball_inverse_mass, State& state, double dt) {
    evaluate_derivative(model, ball_inverse_mass, state, forces_, k_[0]);
    for (int i = 1; i < kStages; ++i) {
        // stage = state + dt·Σ_j a_ij·k_j, one term at a time (add_scaled may write over its base).
        add_scaled(state, k_[0], dt * kA[i][0], stage_);
        for (int j = 1; j < i; ++j) add_scaled(stage_, k_[j], dt * kA[i][j], stage_);
        evaluate_derivative(model, ball_inverse_mass, stage_, forces_, k_[i]);
    }
    for (int j = 0; j < kStages; ++j)
        if (kB[j] != 0) add_scaled(state, k_[j], dt * kB[j], state);
    state.time += dt;
}

}  // namespace tramp
