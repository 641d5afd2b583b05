#include "exact/minimiser.hpp"

#include <Eigen/SparseCholesky>

#include <cmath>
#include <limits>
#include <sstream>

namespace tramp {

namespace {

using Sparse = Eigen::SparseMatrix<double>;

// A pivot of LDLᵀ counts as positive above this fraction of K's largest diagonal entry: a ball
// out of contact has exact zeros there, and round-off leaves ~1e-16 of the diagonal, far below
// the softest mode of any net here (≥ 1e-6 of it: the lowest membrane mode of a 61 × 61 net
// against four contacts at 3e5 N/m).
constexpr double kPivotFraction = 1e-12;
// The smallest shift tried once K alone is not positive definite, as a fraction of K's largest
// diagonal entry, and the one past which no shift is tried (the step would not move).
constexpr double kShiftFloor = 1e-10, kShiftCeiling = 1e10;
// Energy changes below this many ulps of the energy's magnitude are round-off: the sum of a few
// thousand terms (each link, weight and contact) errs by up to about √terms·ε of it.
constexpr double kEnergyRoundOff = 100 * std::numeric_limits<double>::epsilon();

double largest_diagonal(const Sparse& k) {
    const double d = k.diagonal().cwiseAbs().maxCoeff();
    return d > 0 ? d : 1.0;
}

// Whether LDLᵀ of `m` succeeded with every pivot above `floor`: `m` is positive definite.
bool positive_definite(const Eigen::SimplicialLDLT<Sparse>& ldlt, double floor) {
    return ldlt.info() == Eigen::Success && (ldlt.vectorD().array() > floor).all();
}

// p solving (K + λ·I)·p = R, raising λ (from its value, by 4 each time) until K + λ·I is positive
// definite. False when even the ceiling's shift is not.
bool shifted_step(const Sparse& k, const Eigen::VectorXd& r, double& lambda, Eigen::VectorXd& p) {
    const double scale = largest_diagonal(k);
    Sparse identity(k.rows(), k.cols());
    identity.setIdentity();
    Eigen::SimplicialLDLT<Sparse> ldlt;
    ldlt.analyzePattern(k + identity);  // the diagonal is in the pattern even where K has none
    while (lambda <= kShiftCeiling * scale) {
        ldlt.factorize(k + lambda * identity);
        if (positive_definite(ldlt, kPivotFraction * scale)) {
            p = ldlt.solve(r);
            if (p.allFinite()) return true;
        }
        lambda = std::max(4 * lambda, kShiftFloor * scale);
    }
    return false;
}

// How much of the energy fall the quadratic model predicts the step achieved: 1 for a step the
// round-off cannot judge by energy, which is then judged by its residual.
double agreement(const PotentialEvaluation& now, const PotentialEvaluation& trial, double predicted) {
    const double noise = kEnergyRoundOff * std::max(now.energy_magnitude, trial.energy_magnitude);
    if (predicted > noise) return (now.energy - trial.energy) / predicted;
    return trial.force.norm() < now.force.norm() ? 1.0 : 0.0;
}

// After the residual test passes, full Newton steps while each at least halves the largest
// residual component: the answer then sits at the round-off floor of the forces whatever the
// tolerance, so the metrics do not depend on which iterate first passed the test.
constexpr int kPolishSteps = 3;

void polish(const Potential& potential, Sparse& k, PotentialEvaluation& now, MinimiserResult& result) {
    for (int step = 0; step < kPolishSteps; ++step) {
        Eigen::VectorXd trial_u;
        {  // the factor is freed before the trial's tangent is built (exact's memory estimate)
            Eigen::SimplicialLDLT<Sparse> ldlt(k);
            if (!positive_definite(ldlt, kPivotFraction * largest_diagonal(k))) return;
            trial_u = result.displacement + ldlt.solve(now.force);
        }
        Sparse trial_k;
        PotentialEvaluation trial = potential.evaluate(trial_u, &trial_k);
        const double residual = trial.force.lpNorm<Eigen::Infinity>();
        if (!(residual <= 0.5 * result.residual)) return;
        result.displacement = trial_u;
        result.residual = residual;
        result.ball_contacts = trial.ball_contacts;
        now = std::move(trial);
        k = std::move(trial_k);
    }
}

std::string newtons(double force) {
    std::ostringstream text;
    text << force << " N";
    return text.str();
}

// The converged iterate judged: only a stable equilibrium (K positive definite) is an answer. A
// frictionless ball balanced on a single node is the unstable one a symmetric start can reach.
void judge_stability(const Sparse& k, bool ball, MinimiserResult& result) {
    Eigen::SimplicialLDLT<Sparse> ldlt(k);
    result.converged = positive_definite(ldlt, kPivotFraction * largest_diagonal(k));
    if (result.converged) return;
    result.failure = "the equilibrium found is unstable (tangent stiffness not positive definite)";
    if (ball && result.ball_contacts == 1)
        result.failure += ": the ball is balanced on a single node";
    else if (ball)
        result.failure += ": the ball rests on " + std::to_string(result.ball_contacts) + " nodes";
}

}  // namespace

MinimiserResult minimise(const Potential& potential, const MinimiserOptions& options) {
    MinimiserResult result;
    result.tolerance = options.relative_tolerance * potential.force_scale();
    result.displacement = Eigen::VectorXd::Zero(potential.unknowns());
    Sparse k, trial_k;
    PotentialEvaluation now = potential.evaluate(result.displacement, &k);
    double lambda = 0, radius = options.max_step;  // the shift (N/m) and the trust radius (m)
    for (result.iterations = 0; result.iterations < options.max_iterations; ++result.iterations) {
        result.residual = now.force.lpNorm<Eigen::Infinity>();
        result.ball_contacts = now.ball_contacts;
        if (result.residual <= result.tolerance) {
            polish(potential, k, now, result);
            judge_stability(k, potential.has_ball(), result);
            return result;
        }
        Eigen::VectorXd p;
        if (!shifted_step(k, now.force, lambda, p)) {
            result.failure = "no shift makes the tangent stiffness positive definite";
            return result;
        }
        const double longest = p.lpNorm<Eigen::Infinity>();
        if (longest > radius) p *= radius / longest;
        const double taken = std::min(longest, radius);
        const double predicted = now.force.dot(p) - 0.5 * p.dot(k * p);
        const Eigen::VectorXd trial_u = result.displacement + p;
        PotentialEvaluation trial = potential.evaluate(trial_u, &trial_k);
        const double rho = agreement(now, trial, predicted);
        if (rho < 1e-4) {  // the quadratic model does not hold this far: a shorter step
            radius = 0.25 * taken;
            if (radius < kEnergyRoundOff * (1 + result.displacement.lpNorm<Eigen::Infinity>())) break;
            continue;
        }
        result.displacement = trial_u;
        now = std::move(trial);
        std::swap(k, trial_k);
        lambda = lambda / 4 < kShiftFloor * largest_diagonal(k) ? 0 : lambda / 4;  // towards Newton's step
        if (rho > 0.75)
            radius = std::min(4 * radius, options.max_step);
        else if (rho < 0.25)
            radius = 0.5 * taken;
    }
    result.residual = now.force.lpNorm<Eigen::Infinity>();
    result.failure = "no convergence in " + std::to_string(result.iterations) + " iterations (residual " +
        newtons(result.residual) + ", tolerance " + newtons(result.tolerance) + ")";
    return result;
}

}  // namespace tramp
