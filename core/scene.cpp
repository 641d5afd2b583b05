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

InvalidParameter::InvalidParameter(std::string parameter, std::string rule, int trampoline)
    : std::invalid_argument(trampoline < 0 ? rule : rule + " (trampoline " + std::to_string(trampoline) + ")"),
      parameter_(std::move(parameter)),
      rule_(std::move(rule)),
      trampoline_(trampoline) {}

namespace {

void require(bool ok, const char* parameter, const std::string& rule, int trampoline = -1) {
    if (!ok) throw InvalidParameter(parameter, rule, trampoline);
}

// The first of three components (named as the tables name them) that is not finite, or nullptr.
const char* first_non_finite(const Vec3& v, const char* x, const char* y, const char* z) {
    for (int i = 0; i < 3; ++i)
        if (!std::isfinite(v[i])) return i == 0 ? x : i == 1 ? y : z;
    return nullptr;
}

}  // namespace

void validate_scene(const Scene& scene) {
    require(!scene.trampolines.empty(), "scene", "scene has no trampoline");
    for (std::size_t i = 0; i < scene.trampolines.size(); ++i) {
        const auto& t = scene.trampolines[i];
        const int at = static_cast<int>(i);
        require(t.n >= 3, "n", "n must be at least 3", at);
        require(std::isfinite(t.spacing) && t.spacing > 0, "spacing", "spacing must be > 0", at);
        require(std::isfinite(t.node_mass) && t.node_mass > 0, "node_mass", "node_mass must be > 0", at);
        require(std::isfinite(t.stiffness) && t.stiffness >= 0, "stiffness", "stiffness must be >= 0", at);
        require(std::isfinite(t.damping) && t.damping >= 0, "damping", "damping must be >= 0", at);
        require(std::isfinite(t.rest_length) && t.rest_length >= 0, "rest_length", "rest_length must be >= 0", at);
        require(std::isfinite(t.theta_x), "theta_x", "theta_x must be finite", at);
        const char* bad = first_non_finite(t.translation, "x", "y", "z");
        require(!bad, bad ? bad : "", "x, y, z must be finite", at);
    }
    require(std::isfinite(scene.gravity), "gravity", "gravity must be finite");
    if (scene.ball) {
        const auto& b = *scene.ball;
        require(std::isfinite(b.mass) && b.mass > 0, "ball_mass", "ball_mass must be > 0");
        require(std::isfinite(b.radius) && b.radius > 0, "ball_radius", "ball_radius must be > 0");
        const char* position = first_non_finite(b.position, "ball_x", "ball_y", "ball_z");
        require(!position, position ? position : "", "ball_x, ball_y, ball_z must be finite");
        const char* velocity = first_non_finite(b.velocity, "ball_vx", "ball_vy", "ball_vz");
        require(!velocity, velocity ? velocity : "", "ball_vx, ball_vy, ball_vz must be finite");
        require(std::isfinite(b.release_time) && b.release_time >= 0, "release_time", "release_time must be >= 0");
        require(std::isfinite(b.contact_stiffness) && b.contact_stiffness >= 0, "contact_stiffness",
                "contact_stiffness must be >= 0");
    }
}

}  // namespace tramp
