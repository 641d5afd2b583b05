#include "independent/net_layout.hpp"

#include <cmath>

namespace tramp::independent {

namespace {

// Right-hand rotation by `theta` (rad) about x: (u, v, w) ↦ (u, v·cos − w·sin, v·sin + w·cos).
Eigen::Matrix3d rotation_about_x(double theta) {
    Eigen::Matrix3d r;
    r << 1, 0, 0, 0, std::cos(theta), -std::sin(theta), 0, std::sin(theta), std::cos(theta);
    return r;
}

void add_net(const TrampolineSpec& spec, int t, NetLayout& layout) {
    const int n = spec.n, first = layout.nodes;
    NetFrame frame{first,           n, spec.spacing, spec.spacing * (n - 1) / 2.0, rotation_about_x(spec.theta_x),
                   spec.translation};
    layout.nodes += n * n;
    layout.flat.conservativeResize(3, layout.nodes);
    layout.mass.conservativeResize(layout.nodes);
    layout.inverse_mass.conservativeResize(layout.nodes);
    for (int iy = 0; iy < n; ++iy)
        for (int ix = 0; ix < n; ++ix) {
            const int id = first + ix + n * iy;
            const Eigen::Vector3d local(ix * spec.spacing - frame.half_width, iy * spec.spacing - frame.half_width, 0);
            layout.flat.col(id) = frame.rotation * local + frame.centre;
            const bool fixed = ix == 0 || iy == 0 || ix == n - 1 || iy == n - 1;
            layout.mass[id] = spec.node_mass;
            layout.inverse_mass[id] = fixed ? 0.0 : 1.0 / spec.node_mass;
            layout.net_of.push_back(t);
            if (ix < n - 1) layout.links.push_back({id, id + 1, spec.stiffness, spec.damping, spec.rest_length});
            if (iy < n - 1) layout.links.push_back({id, id + n, spec.stiffness, spec.damping, spec.rest_length});
        }
    layout.frames.push_back(frame);
}

}  // namespace

NetLayout lay_out(const Scene& scene) {
    NetLayout layout;
    for (int t = 0; t < static_cast<int>(scene.trampolines.size()); ++t) add_net(scene.trampolines[t], t, layout);
    return layout;
}

}  // namespace tramp::independent
