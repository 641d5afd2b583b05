// The stable equilibrium of a Potential, found as a local minimum of its energy by Newton's method
// with a Levenberg–Marquardt shift (docs/engines.md#exact): each step solves (K + λ·I)·p = R with
// λ ≥ 0 the smallest tried that makes K + λ·I positive definite, caps the step, and is taken only
// if the energy falls by at least 1e-4 of what the quadratic model predicts (or, where that fall
// is below the energy's round-off, if the residual falls). A ball touching no node, whose rows of
// K are zero, is thus moved downhill instead of making the step singular.
#pragma once

#include "exact/potential.hpp"

#include <string>

namespace tramp {

struct MinimiserOptions {
    double relative_tolerance = 1e-11;  // of Potential::force_scale() (docs/engines.md#exact)
    int max_iterations = 500;
    double max_step = 0.25;  // m, the largest move of any unknown in one step
};

struct MinimiserResult {
    bool converged = false;
    int iterations = 0;
    double residual = 0;  // largest force component left on any unknown (N)
    double tolerance = 0;  // the residual test's bound (N)
    Eigen::VectorXd displacement;  // u at the last accepted iterate
    int ball_contacts = 0;  // nodes inside the ball there
    std::string failure;  // why it did not converge
};

MinimiserResult minimise(const Potential& potential, const MinimiserOptions& options);

}  // namespace tramp
