#include "core/scene.hpp"

#include <cmath>
#include <stdexcept>

namespace tramp {

Vec3 TrampolineSpec::to_world(double u, double v, double w) const {
    const double c = std::cos(theta_x), s = std::sin(theta_x);
    return Vec3(u, v * c - w * s, v * s + w * c) + translation;
}

Vec3 TrampolineSpec::to_local(const Vec3& world) const {
    const double c = std::cos(theta_x), s = std::sin(theta_x);
    const Vec3 d = world - translation;
    return Vec3(d.x(), d.y() * c + d.z() * s, -d.y() * s + d.z() * c);
}

int Scene::total_nodes() const {
    int total = 0;
    for (const auto& t : trampolines) total += t.node_count();
    return total;
}

int Scene::node_offset(int trampoline) const {
    int offset = 0;
    for (int i = 0; i < trampoline; ++i) offset += trampolines[i].node_count();
    return offset;
}

std::string Scene::describe_node(int global_index) const {
    int t = 0;
    while (t + 1 < static_cast<int>(trampolines.size()) && global_index >= node_offset(t + 1)) ++t;
    return "node " + std::to_string(global_index - node_offset(t)) + " of trampoline " + std::to_string(t);
}

namespace {
void require(bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument(what);
}
bool finite(const Vec3& v) { return v.allFinite(); }
}  // namespace

void validate_scene(const Scene& scene) {
    require(!scene.trampolines.empty(), "scene has no trampoline");
    for (std::size_t i = 0; i < scene.trampolines.size(); ++i) {
        const auto& t = scene.trampolines[i];
        const std::string at = " (trampoline " + std::to_string(i) + ")";
        require(t.n >= 3, "n must be at least 3" + at);
        require(std::isfinite(t.spacing) && t.spacing > 0, "spacing must be > 0" + at);
        require(std::isfinite(t.node_mass) && t.node_mass > 0, "node_mass must be > 0" + at);
        require(std::isfinite(t.stiffness) && t.stiffness >= 0, "stiffness must be >= 0" + at);
        require(std::isfinite(t.damping) && t.damping >= 0, "damping must be >= 0" + at);
        require(std::isfinite(t.rest_length) && t.rest_length >= 0, "rest_length must be >= 0" + at);
        require(std::isfinite(t.theta_x), "theta_x must be finite" + at);
        require(finite(t.translation), "x, y, z must be finite" + at);
    }
    require(std::isfinite(scene.gravity), "gravity must be finite");
    if (scene.ball) {
        const auto& b = *scene.ball;
        require(std::isfinite(b.mass) && b.mass > 0, "ball_mass must be > 0");
        require(std::isfinite(b.radius) && b.radius > 0, "ball_radius must be > 0");
        require(finite(b.position), "ball_x, ball_y, ball_z must be finite");
        require(finite(b.velocity), "ball_vx, ball_vy, ball_vz must be finite");
        require(std::isfinite(b.release_time) && b.release_time >= 0, "release_time must be >= 0");
        require(std::isfinite(b.contact_stiffness) && b.contact_stiffness >= 0,
                "contact_stiffness must be >= 0");
    }
}

}  // namespace tramp
