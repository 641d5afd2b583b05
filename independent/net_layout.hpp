// The nets of a scene as the independent engine holds them, built from core/'s scene data by its
// own reading of docs/physics.md (geometry, links, fixed boundary): no geometry of core/scene.* is
// called, so a defect there cannot move this engine with the others.
#pragma once

#include "core/scene.hpp"

#include <Eigen/Core>

#include <vector>

namespace tramp::independent {

// One spring–dashpot link between nodes `i` and `j` (indices into the concatenated nodes).
struct Link {
    int i, j;
    double stiffness;  // N/m
    double damping;  // N·s/m, along the link
    double rest_length;  // m
};

// One net's frame: world = rotation·(u, v, w) + centre, rotation = Rx(theta_x).
struct NetFrame {
    int first_node;  // index of its node (0, 0) in the concatenated nodes
    int n;  // nodes per side
    double spacing;  // m
    double half_width;  // m, a·(n − 1)/2
    Eigen::Matrix3d rotation;
    Eigen::Vector3d centre;  // m
};

struct NetLayout {
    int nodes = 0;
    Eigen::Matrix3Xd flat;  // m, every node's position at t = 0
    Eigen::VectorXd mass;  // kg per node
    Eigen::VectorXd inverse_mass;  // 1/kg, 0 on the fixed boundary
    std::vector<int> net_of;  // the trampoline each node belongs to
    std::vector<Link> links;
    std::vector<NetFrame> frames;

    // (u, v, w) of a world point in net `t`'s frame: rotation⁻¹·(X − centre).
    Eigen::Vector3d to_local(int t, const Eigen::Vector3d& world) const {
        return frames[t].rotation.transpose() * (world - frames[t].centre);
    }
};

NetLayout lay_out(const Scene& scene);

}  // namespace tramp::independent
