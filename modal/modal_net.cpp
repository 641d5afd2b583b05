#include "modal/modal_net.hpp"

namespace tramp {

std::vector<ModalCoordinates> modal_coordinates(const Scene& scene, const State& state) {
    std::vector<ModalCoordinates> nets;
    for (int t = 0; t < static_cast<int>(scene.trampolines.size()); ++t) {
        ModalCoordinates c{net_modes(scene, t), {}, {}};
        const auto free = static_cast<Eigen::Index>(c.modes.free_nodes.size());
        Eigen::MatrixXd offset(free, 3), velocity(free, 3);
        for (Eigen::Index i = 0; i < free; ++i) {
            const int node = c.modes.free_nodes[i];
            offset.row(i) = state.position.at(node).transpose() - c.modes.rest.row(i);
            velocity.row(i) = state.velocity.at(node).transpose();
        }
        // V is orthonormal: q = Vᵀ·(r − r_rest).
        c.q = c.modes.shapes.transpose() * offset;
        c.rate = c.modes.shapes.transpose() * velocity;
        nets.push_back(std::move(c));
    }
    return nets;
}

void write_nodes(const std::vector<ModalCoordinates>& nets, State& state) {
    for (const ModalCoordinates& c : nets) {
        const Eigen::MatrixXd position = c.modes.rest + c.modes.shapes * c.q;
        const Eigen::MatrixXd velocity = c.modes.shapes * c.rate;
        for (std::size_t i = 0; i < c.modes.free_nodes.size(); ++i) {
            const auto row = static_cast<Eigen::Index>(i);
            state.position.set(c.modes.free_nodes[i], position.row(row).transpose());
            state.velocity.set(c.modes.free_nodes[i], velocity.row(row).transpose());
        }
    }
}

}  // namespace tramp
