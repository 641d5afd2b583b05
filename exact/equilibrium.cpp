#include "exact/equilibrium.hpp"

#include "core/link_tangent.hpp"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <Eigen/SparseLU>

#include <cmath>
#include <vector>

namespace tramp {

namespace {

using Matrix3 = Eigen::Matrix3d;
using Triplets = std::vector<Eigen::Triplet<double>>;

// Maps every free node and the ball to a block of three unknowns; fixed nodes have none.
struct Unknowns {
    std::vector<int> block_of_node;  // −1 for fixed nodes
    int ball_block = -1;
    int blocks = 0;
};

Unknowns number_unknowns(const Scene& scene) {
    Unknowns u;
    for (const auto& t : scene.trampolines)
        for (int iy = 0; iy < t.n; ++iy)
            for (int ix = 0; ix < t.n; ++ix) u.block_of_node.push_back(t.is_boundary(ix, iy) ? -1 : u.blocks++);
    if (scene.ball) u.ball_block = u.blocks++;
    return u;
}

// Residual R (net force on each unknown) and tangent stiffness K = −∂R/∂x at state s.
class EquilibriumSystem {
public:
    EquilibriumSystem(const Scene& scene, const Unknowns& unknowns) : scene_(scene), u_(unknowns) {}

    Eigen::VectorXd residual(const State& s, Triplets* stiffness) const {
        Eigen::VectorXd r = Eigen::VectorXd::Zero(3 * u_.blocks);
        if (stiffness) stiffness->clear();
        int offset = 0;
        for (const auto& t : scene_.trampolines) {
            for (int iy = 0; iy < t.n; ++iy)
                for (int ix = 0; ix < t.n; ++ix) {
                    const int i = offset + ix + t.n * iy;
                    if (u_.block_of_node[i] >= 0) r(3 * u_.block_of_node[i] + 2) -= t.node_mass * scene_.gravity;
                    if (ix < t.n - 1) add_link(t, s, i, i + 1, r, stiffness);
                    if (iy < t.n - 1) add_link(t, s, i, i + t.n, r, stiffness);
                }
            offset += t.node_count();
        }
        if (scene_.ball) add_ball(s, r, stiffness);
        return r;
    }

private:
    // Pair force f on `a` (−f on `b`) with ∂f/∂(X_b − X_a) = J: K gets +J on the diagonal blocks
    // and −J off them (K = −∂R/∂x, R_a = f, R_b = −f).
    void add_pair(int a, int b, const Vec3& f, const Matrix3& jacobian, Eigen::VectorXd& r, Triplets* k) const {
        const int blocks[2] = {a, b};
        const double signs[2] = {1.0, -1.0};
        for (int p = 0; p < 2; ++p) {
            if (blocks[p] < 0) continue;
            r.segment<3>(3 * blocks[p]) += signs[p] * f;
            if (!k) continue;
            for (int q = 0; q < 2; ++q) {
                if (blocks[q] < 0) continue;
                const double sign = (p == q) ? 1.0 : -1.0;
                for (int row = 0; row < 3; ++row)
                    for (int col = 0; col < 3; ++col)
                        k->emplace_back(3 * blocks[p] + row, 3 * blocks[q] + col, sign * jacobian(row, col));
            }
        }
    }

    void add_link(const TrampolineSpec& t, const State& s, int a, int b, Eigen::VectorXd& r, Triplets* k) const {
        const Vec3 d = s.position.at(b) - s.position.at(a);
        const double length = d.norm();
        if (length == 0) return;
        const Vec3 f = t.stiffness * (length - t.rest_length) * d / length;  // f_a = k·(L − L0)·d̂
        add_pair(u_.block_of_node[a], u_.block_of_node[b], f, link_tangent(d, t.stiffness, t.rest_length), r, k);
    }

    void add_ball(const State& s, Eigen::VectorXd& r, Triplets* k) const {
        const BallSpec& ball = *scene_.ball;
        r(3 * u_.ball_block + 2) -= ball.mass * scene_.gravity;
        for (int i = 0; i < s.position.size(); ++i) {
            // Pair: the ball (as "a") and node i (as "b"): the node gets push, the ball −push.
            const Vec3 d = s.position.at(i) - s.ball_position;
            const double distance = d.norm();
            if (distance > ball.radius || distance == 0) continue;
            const Vec3 e = d / distance;
            const Vec3 push = ball.contact_stiffness * (ball.radius - distance) * e;
            // ∂push/∂d = k_c·[(r/D − 1)·I − (r/D)·e·eᵀ]; the force on the ball is −push.
            const double ratio = ball.radius / distance;
            const Matrix3 j =
                ball.contact_stiffness * ((ratio - 1.0) * Matrix3::Identity() - ratio * e * e.transpose());
            add_pair(u_.ball_block, u_.block_of_node[i], -push, -j, r, k);
        }
    }

    const Scene& scene_;
    const Unknowns& u_;
};

void apply(const Unknowns& u, const Eigen::VectorXd& dx, double step, State& s) {
    for (int i = 0; i < static_cast<int>(u.block_of_node.size()); ++i) {
        const int b = u.block_of_node[i];
        if (b >= 0) s.position.set(i, s.position.at(i) + step * dx.segment<3>(3 * b));
    }
    if (u.ball_block >= 0) s.ball_position += step * dx.segment<3>(3 * u.ball_block);
}

bool solve(const Eigen::SparseMatrix<double>& k, const Eigen::VectorXd& r, Eigen::VectorXd& dx) {
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(k);
    if (ldlt.info() == Eigen::Success) {
        dx = ldlt.solve(r);
        if (ldlt.info() == Eigen::Success && dx.allFinite()) return true;
    }
    // Indefinite tangents (compressed links, a node at the edge of contact) may defeat LDLᵀ
    // without pivoting; LU pivots.
    Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
    lu.compute(k);
    if (lu.info() != Eigen::Success) return false;
    dx = lu.solve(r);
    return lu.info() == Eigen::Success && dx.allFinite();
}

}  // namespace

namespace {

// Newton from `start`; on success also checks that the equilibrium is stable (K positive
// definite), since a compressed (slack) net also balances gravity as an inverted arch.
EquilibriumResult newton(const Scene& scene, const State& start, const EquilibriumOptions& options);

}  // namespace

EquilibriumResult solve_equilibrium(const Scene& scene, const EquilibriumOptions& options) {
    validate_scene(scene);
    bool any_rest_length = false;
    for (const auto& t : scene.trampolines) any_rest_length = any_rest_length || t.rest_length > 0;
    if (!any_rest_length) return newton(scene, initial_state(scene), options);
    // Start from the zero-rest-length net, which is linear and always hangs: from the flat state a
    // slack net may converge to the arch above it.
    Scene linear = scene;
    for (auto& t : linear.trampolines) t.rest_length = 0;
    const EquilibriumResult hanging = newton(linear, initial_state(linear), options);
    if (hanging.converged) {
        State start = initial_state(scene);
        start.position = hanging.state.position;
        start.ball_position = hanging.state.ball_position;
        EquilibriumResult warm = newton(scene, start, options);
        if (warm.converged) return warm;
    }
    return newton(scene, initial_state(scene), options);
}

namespace {

bool stable(const Eigen::SparseMatrix<double>& k) {
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(k);
    return ldlt.info() == Eigen::Success && (ldlt.vectorD().array() > 0).all();
}

EquilibriumResult newton(const Scene& scene, const State& start, const EquilibriumOptions& options) {
    const Unknowns unknowns = number_unknowns(scene);
    const EquilibriumSystem system(scene, unknowns);
    EquilibriumResult result;
    result.state = start;
    Triplets triplets;
    Eigen::SparseMatrix<double> k(3 * unknowns.blocks, 3 * unknowns.blocks);
    Eigen::VectorXd r = system.residual(result.state, &triplets);
    for (result.iterations = 0; result.iterations < options.max_iterations; ++result.iterations) {
        result.residual = r.lpNorm<Eigen::Infinity>();
        if (result.residual < options.residual_tolerance) {
            k.setFromTriplets(triplets.begin(), triplets.end());
            result.converged = stable(k);
            if (!result.converged)
                result.failure = "the equilibrium found is unstable (tangent stiffness not positive definite)";
            return result;
        }
        k.setFromTriplets(triplets.begin(), triplets.end());
        Eigen::VectorXd dx;
        if (!solve(k, r, dx)) {
            result.failure = "the tangent stiffness is singular";
            return result;
        }
        // K·dx = R moves every unknown along the force: backtrack until |R| drops.
        const double norm = r.norm();
        double step = 1.0;
        State trial;
        Eigen::VectorXd trial_r;
        for (int halving = 0;; ++halving) {
            trial = result.state;
            apply(unknowns, dx, step, trial);
            trial_r = system.residual(trial, nullptr);
            if (trial_r.norm() < norm) break;
            if (halving == 40) {
                result.failure = "the line search found no step that lowers the residual (" +
                    std::to_string(result.residual) + " N)";
                return result;
            }
            step *= 0.5;
        }
        result.state = trial;
        r = system.residual(result.state, &triplets);
    }
    result.residual = r.lpNorm<Eigen::Infinity>();
    result.failure = "no convergence in " + std::to_string(options.max_iterations) + " Newton iterations";
    return result;
}

}  // namespace

}  // namespace tramp
