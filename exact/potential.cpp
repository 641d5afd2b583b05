#include "exact/potential.hpp"

#include "core/link_tangent.hpp"

#include <algorithm>
#include <cmath>

namespace tramp {

namespace {

using Triplets = std::vector<Eigen::Triplet<double>>;

// A pair term whose energy depends on d = X_b − X_a, with ∂E/∂d = dE and ∂²E/∂d² = H: the force
// on a is +dE, on b −dE; K gets +H on the diagonal blocks and −H off them.
void add_pair(int a, int b, const Vec3& dE, const Eigen::Matrix3d& H, Eigen::VectorXd& force, Triplets* k) {
    const int blocks[2] = {a, b};
    const double signs[2] = {1.0, -1.0};
    for (int p = 0; p < 2; ++p) {
        if (blocks[p] < 0) continue;
        force.segment<3>(3 * blocks[p]) += signs[p] * dE;
        if (!k) continue;
        for (int q = 0; q < 2; ++q) {
            if (blocks[q] < 0) continue;
            for (int row = 0; row < 3; ++row)
                for (int col = 0; col < 3; ++col)
                    k->emplace_back(3 * blocks[p] + row, 3 * blocks[q] + col, signs[p] * signs[q] * H(row, col));
        }
    }
}

Vec3 displacement(const Eigen::VectorXd& u, int block) {
    return block < 0 ? Vec3::Zero() : Vec3(u.segment<3>(3 * block));
}

}  // namespace

Potential::Potential(const Scene& scene, const State& reference) : reference_(reference) {
    int offset = 0;
    for (const auto& t : scene.trampolines) {
        for (int iy = 0; iy < t.n; ++iy)
            for (int ix = 0; ix < t.n; ++ix) block_of_node_.push_back(t.is_boundary(ix, iy) ? -1 : blocks_++);
        for (int iy = 0; iy < t.n; ++iy)
            for (int ix = 0; ix < t.n; ++ix) {
                const int i = offset + ix + t.n * iy;
                if (block_of_node_[i] >= 0) weights_.push_back({block_of_node_[i], t.node_mass * scene.gravity});
                for (const int j : {ix < t.n - 1 ? i + 1 : -1, iy < t.n - 1 ? i + t.n : -1}) {
                    if (j < 0 || (block_of_node_[i] < 0 && block_of_node_[j] < 0)) continue;
                    const Vec3 d = reference.position.at(j) - reference.position.at(i);
                    links_.push_back({block_of_node_[i], block_of_node_[j], d, t.stiffness, t.rest_length});
                }
            }
        force_scale_ =
            std::max({force_scale_, t.node_mass * scene.gravity, t.stiffness * std::abs(t.spacing - t.rest_length)});
        offset += t.node_count();
    }
    if (!scene.ball) return;
    ball_block_ = blocks_++;
    weights_.push_back({ball_block_, scene.ball->mass * scene.gravity});
    force_scale_ = std::max(force_scale_, scene.ball->mass * scene.gravity);
    radius_ = scene.ball->radius;
    contact_stiffness_ = scene.ball->contact_stiffness;
    for (int i = 0; i < reference.position.size(); ++i)
        node_from_ball_.push_back(reference.position.at(i) - reference.ball_position);
}

void Potential::add_link(const Link& link, const Eigen::VectorXd& u, PotentialEvaluation& e, Triplets* k) const {
    const Vec3 d = link.reference_difference + displacement(u, link.b) - displacement(u, link.a);
    const double length = d.norm();
    const double stretch = length - link.rest_length;
    const double energy = 0.5 * link.stiffness * stretch * stretch;
    e.energy += energy;
    e.energy_magnitude += energy;
    // ∂E/∂d = k·(L − L0)·d̂; a zero-length link (L0 = 0 only) has the limit 0 and tangent k·I.
    const Vec3 dE = length == 0 ? Vec3::Zero() : Vec3(link.stiffness * stretch * d / length);
    add_pair(link.a, link.b, dE, link_tangent(d, link.stiffness, link.rest_length), e.force, k);
}

// The penalty is a spring of rest length R that only pushes: E = ½k_c(R − D)² for D ≤ R, with
// d = X_i − C, the ball as the pair's first end.
void Potential::add_contacts(const Eigen::VectorXd& u, PotentialEvaluation& e, Triplets* k) const {
    const Vec3 ball = displacement(u, ball_block_);
    for (int i = 0; i < static_cast<int>(node_from_ball_.size()); ++i) {
        const Vec3 d = node_from_ball_[i] + displacement(u, block_of_node_[i]) - ball;
        const double distance = d.norm();
        if (distance > radius_ || distance == 0) continue;
        ++e.ball_contacts;
        const double depth = radius_ - distance;
        const double energy = 0.5 * contact_stiffness_ * depth * depth;
        e.energy += energy;
        e.energy_magnitude += energy;
        const Vec3 dE = -contact_stiffness_ * depth * d / distance;
        add_pair(ball_block_, block_of_node_[i], dE, link_tangent(d, contact_stiffness_, radius_), e.force, k);
    }
}

PotentialEvaluation Potential::evaluate(const Eigen::VectorXd& u, Eigen::SparseMatrix<double>* stiffness) const {
    PotentialEvaluation e;
    e.force = Eigen::VectorXd::Zero(unknowns());
    Triplets triplets;
    Triplets* k = stiffness ? &triplets : nullptr;
    for (const Weight& w : weights_) {
        const double energy = w.weight * u(3 * w.block + 2);
        e.energy += energy;
        e.energy_magnitude += std::abs(energy);
        e.force(3 * w.block + 2) -= w.weight;
    }
    for (const Link& link : links_) add_link(link, u, e, k);
    if (ball_block_ >= 0) add_contacts(u, e, k);
    if (stiffness) {
        stiffness->resize(unknowns(), unknowns());
        stiffness->setFromTriplets(triplets.begin(), triplets.end());
    }
    return e;
}

State Potential::state(const Eigen::VectorXd& u) const {
    State s = reference_;
    for (int i = 0; i < static_cast<int>(block_of_node_.size()); ++i)
        if (block_of_node_[i] >= 0) s.position.set(i, s.position.at(i) + displacement(u, block_of_node_[i]));
    if (ball_block_ >= 0) s.ball_position += displacement(u, ball_block_);
    s.velocity.set_zero();
    s.ball_velocity.setZero();
    return s;
}

}  // namespace tramp
