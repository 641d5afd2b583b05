#include "model/integrators/implicit_euler.hpp"

#include "core/link_tangent.hpp"

#include <Eigen/SparseLU>

#include <algorithm>
#include <stdexcept>

namespace tramp {

using Sparse = Eigen::SparseMatrix<double>;

struct ImplicitEuler::Net {
    TrampolineSpec spec;
    int offset = 0;
    std::vector<int> free_nodes;  // node index within the trampoline
    std::vector<int> unknown;  // node → row of its free node, −1 when fixed
    Eigen::SimplicialLLT<Sparse> scalar;  // m·I + dt²·k·Laplacian, rest length 0 only
};

ImplicitEuler::ImplicitEuler() = default;
ImplicitEuler::~ImplicitEuler() = default;

Eigen::Matrix2d ImplicitEuler::amplification(const DampedMode& mode, double h) const {
    const double s = 1 + mode.omega2_links * h * h, w = mode.omega2(), damp = 1 - mode.two_gamma * h;
    Eigen::Matrix2d a;
    a << 1 - h * h * w / s, h * damp / s, -h * w / s, damp / s;
    return a;
}

namespace {

// Neighbours of node id in its grid that are joined to it by a link.
template <typename Visit>
void for_each_link_end(const TrampolineSpec& t, int id, Visit visit) {
    const int ix = id % t.n, iy = id / t.n;
    if (ix > 0) visit(id - 1);
    if (ix < t.n - 1) visit(id + 1);
    if (iy > 0) visit(id - t.n);
    if (iy < t.n - 1) visit(id + t.n);
}

}  // namespace

void ImplicitEuler::prepare(const ForceModel& model, double dt) {
    nets_.clear();
    const Scene& scene = model.scene();
    for (int index = 0; index < static_cast<int>(scene.trampolines.size()); ++index) {
        auto net = std::make_unique<Net>();
        net->spec = scene.trampolines[index];
        net->offset = scene.node_offset(index);
        net->unknown.assign(net->spec.node_count(), -1);
        for (int id = 0; id < net->spec.node_count(); ++id)
            if (model.inverse_mass()[net->offset + id] > 0) {
                net->unknown[id] = static_cast<int>(net->free_nodes.size());
                net->free_nodes.push_back(id);
            }
        if (net->spec.rest_length == 0) {
            std::vector<Eigen::Triplet<double>> entries;
            const double k = dt * dt * net->spec.stiffness;
            for (int row = 0; row < static_cast<int>(net->free_nodes.size()); ++row) {
                const int id = net->free_nodes[row];
                double diagonal = net->spec.node_mass;
                for_each_link_end(net->spec, id, [&](int other) {
                    diagonal += k;
                    if (net->unknown[other] >= 0) entries.emplace_back(row, net->unknown[other], -k);
                });
                entries.emplace_back(row, row, diagonal);
            }
            Sparse a(static_cast<int>(net->free_nodes.size()), static_cast<int>(net->free_nodes.size()));
            a.setFromTriplets(entries.begin(), entries.end());
            net->scalar.compute(a);
            if (net->scalar.info() != Eigen::Success) throw std::runtime_error("implicit_euler: factorisation failed");
        }
        nets_.push_back(std::move(net));
    }
    prepared_dt_ = dt;
}

void ImplicitEuler::solve_linear_springs(const Net& net, State& state, double dt) const {
    const int free = static_cast<int>(net.free_nodes.size());
    const double m = net.spec.node_mass;
    // Right-hand side M·v + dt·F per coordinate; the same factor solves all three.
    auto solve = [&](Eigen::ArrayXd& v, const Eigen::ArrayXd& f) {
        Eigen::VectorXd rhs(free);
        for (int r = 0; r < free; ++r) {
            const int i = net.offset + net.free_nodes[r];
            rhs[r] = m * v[i] + dt * f[i];
        }
        const Eigen::VectorXd next = net.scalar.solve(rhs);
        for (int r = 0; r < free; ++r) v[net.offset + net.free_nodes[r]] = next[r];
    };
    solve(state.velocity.x, forces_.node.x);
    solve(state.velocity.y, forces_.node.y);
    solve(state.velocity.z, forces_.node.z);
}

void ImplicitEuler::solve_tangent_springs(const Net& net, State& state, double dt) const {
    const int free = static_cast<int>(net.free_nodes.size());
    const double m = net.spec.node_mass;
    // The 3×3 blocks of M + dt²·K at the current link directions.
    std::vector<Eigen::Triplet<double>> entries;
    Eigen::VectorXd rhs(3 * free);
    for (int r = 0; r < free; ++r) {
        const int id = net.free_nodes[r], i = net.offset + id;
        Eigen::Matrix3d diagonal = m * Eigen::Matrix3d::Identity();
        for_each_link_end(net.spec, id, [&](int other) {
            const Eigen::Matrix3d k = dt * dt *
                link_tangent(state.position.at(net.offset + other) - state.position.at(i), net.spec.stiffness,
                             net.spec.rest_length);
            diagonal += k;
            if (net.unknown[other] >= 0)
                for (int a = 0; a < 3; ++a)
                    for (int b = 0; b < 3; ++b) entries.emplace_back(3 * r + a, 3 * net.unknown[other] + b, -k(a, b));
        });
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b) entries.emplace_back(3 * r + a, 3 * r + b, diagonal(a, b));
        rhs.segment<3>(3 * r) = m * state.velocity.at(i) + dt * forces_.node.at(i);
    }
    Sparse a(3 * free, 3 * free);
    a.setFromTriplets(entries.begin(), entries.end());
    // Compressed links (rest length above their length) make K indefinite: LU, not Cholesky.
    Eigen::SparseLU<Sparse> lu(a);
    if (lu.info() != Eigen::Success) throw std::runtime_error("implicit_euler: singular step matrix");
    const Eigen::VectorXd next = lu.solve(rhs);
    for (int r = 0; r < free; ++r) state.velocity.set(net.offset + net.free_nodes[r], next.segment<3>(3 * r));
}

void ImplicitEuler::step(const ForceModel& model, double ball_inverse_mass, State& state, double dt) {
    if (dt != prepared_dt_ || nets_.size() != model.scene().trampolines.size()) prepare(model, dt);
    // Every force from the state at t; the springs' part is then taken implicitly per net.
    model.evaluate(state, forces_);
    for (const auto& net : nets_) {
        if (net->spec.rest_length == 0)
            solve_linear_springs(*net, state, dt);
        else
            solve_tangent_springs(*net, state, dt);
    }
    // Positions with the new velocities; the ball explicitly, as in symplectic Euler.
    state.position.x += dt * state.velocity.x;
    state.position.y += dt * state.velocity.y;
    state.position.z += dt * state.velocity.z;
    state.ball_velocity += dt * ball_inverse_mass * forces_.ball;
    state.ball_position += dt * state.ball_velocity;
    state.time += dt;
}

}  // namespace tramp
