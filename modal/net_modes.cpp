#include "modal/net_modes.hpp"

#include <Eigen/Eigenvalues>

namespace tramp {

namespace {

// The free node at grid (ix, iy) as a row of the free block: interior nodes in row-major order.
int free_row(int n, int ix, int iy) { return (iy - 1) * (n - 2) + (ix - 1); }

}  // namespace

NetModes net_modes(const Scene& scene, int t) {
    const TrampolineSpec& net = scene.trampolines[t];
    const int n = net.n, free = (n - 2) * (n - 2), offset = scene.node_offset(t);
    NetModes modes;
    Eigen::MatrixXd laplacian = Eigen::MatrixXd::Zero(free, free);
    // Σ of the fixed neighbours' positions, plus the weight over the stiffness: L·r_rest = this.
    Eigen::MatrixXd load = Eigen::MatrixXd::Zero(free, 3);
    const Eigen::RowVector3d weight(0, 0, -net.node_mass * scene.gravity / net.stiffness);
    constexpr int kSteps[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
    for (int iy = 1; iy < n - 1; ++iy)
        for (int ix = 1; ix < n - 1; ++ix) {
            const int row = free_row(n, ix, iy);
            modes.free_nodes.push_back(offset + iy * n + ix);
            load.row(row) = weight;
            for (const auto& d : kSteps) {
                const int jx = ix + d[0], jy = iy + d[1];
                laplacian(row, row) += 1.0;
                if (net.is_boundary(jx, jy))
                    load.row(row) += net.flat_position(jx, jy).transpose();
                else
                    laplacian(row, free_row(n, jx, jy)) -= 1.0;
            }
        }
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(laplacian);
    modes.shapes = solver.eigenvectors();
    const Eigen::VectorXd lambda = solver.eigenvalues();
    modes.omega2 = lambda * (net.stiffness / net.node_mass);
    // r_rest = V·diag(1/λ)·Vᵀ·load: L is positive definite (every free node reaches the boundary).
    modes.rest = modes.shapes * (lambda.cwiseInverse().asDiagonal() * (modes.shapes.transpose() * load));
    return modes;
}

}  // namespace tramp
