// The potential energy of a static problem and its derivatives, in the displacements u of the free
// nodes and the ball from a reference state: E(u) = Σ ½k(L − L0)² over the links + Σ m·g·u_z over
// the free nodes and the ball + Σ ½k_c(R − D)² over the nodes inside the ball. The force on the
// unknowns is R = −∂E/∂u and the tangent stiffness K = ∂²E/∂u². Dashpots carry no force at rest.
// Every term is computed from differences of the reference positions, taken once, plus
// displacements, so a net far from the origin keeps the precision of one at it.
#pragma once

#include "core/scene.hpp"
#include "core/state.hpp"

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <vector>

namespace tramp {

struct PotentialEvaluation {
    double energy = 0;  // J, relative to the reference state's gravity potential
    double energy_magnitude = 0;  // J, Σ |term|: the scale of the energy's round-off
    Eigen::VectorXd force;  // R = −∂E/∂u (N), three components per unknown
    int ball_contacts = 0;  // nodes inside the ball
};

class Potential {
public:
    // The unknowns are the free (non-boundary) nodes of every trampoline and the ball, if any.
    Potential(const Scene& scene, const State& reference);

    int unknowns() const { return 3 * blocks_; }
    bool has_ball() const { return ball_block_ >= 0; }
    // E, R and, when `stiffness` is given, K at displacement u.
    PotentialEvaluation evaluate(const Eigen::VectorXd& u, Eigen::SparseMatrix<double>* stiffness) const;
    // The reference state moved by u (velocities zero).
    State state(const Eigen::VectorXd& u) const;
    // The force scale of the residual test (docs/engines.md#exact): the largest of a node's weight,
    // the ball's weight and a link's force in the flat net, k·|spacing − L0| (N).
    double force_scale() const { return force_scale_; }

private:
    struct Link {
        int a, b;  // blocks, −1 for a fixed node
        Vec3 reference_difference;  // X_b − X_a in the reference state (m)
        double stiffness, rest_length;
    };
    struct Weight {
        int block;
        double weight;  // m·g (N)
    };
    void add_link(const Link& link, const Eigen::VectorXd& u, PotentialEvaluation& e,
                  std::vector<Eigen::Triplet<double>>* k) const;
    void add_contacts(const Eigen::VectorXd& u, PotentialEvaluation& e, std::vector<Eigen::Triplet<double>>* k) const;

    State reference_;
    std::vector<int> block_of_node_;  // −1 for fixed nodes
    int ball_block_ = -1;
    int blocks_ = 0;
    std::vector<Link> links_;
    std::vector<Weight> weights_;
    std::vector<Vec3> node_from_ball_;  // X_i − C in the reference state (m)
    double radius_ = 0, contact_stiffness_ = 0;
    double force_scale_ = 0;
};

}  // namespace tramp
