#include "tables/physical_parameters.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <utility>

namespace tramp {

namespace {

using TrampolineValue = std::function<double(const TrampolineSpec&)>;
using CaseValue = std::function<double(const Scene&)>;

const std::vector<std::pair<std::string, TrampolineValue>>& scene_parameters() {
    static const std::vector<std::pair<std::string, TrampolineValue>> parameters = {
        {"spacing", [](const TrampolineSpec& t) { return t.spacing; }},
        {"node_mass", [](const TrampolineSpec& t) { return t.node_mass; }},
        {"stiffness", [](const TrampolineSpec& t) { return t.stiffness; }},
        {"damping", [](const TrampolineSpec& t) { return t.damping; }},
        {"rest_length", [](const TrampolineSpec& t) { return t.rest_length; }},
        {"theta_x", [](const TrampolineSpec& t) { return t.theta_x; }},
        {"x", [](const TrampolineSpec& t) { return t.translation.x(); }},
        {"y", [](const TrampolineSpec& t) { return t.translation.y(); }},
        {"z", [](const TrampolineSpec& t) { return t.translation.z(); }},
    };
    return parameters;
}

// A ball column of a case without a ball has no value.
double of_ball(const Scene& s, const std::function<double(const BallSpec&)>& value) {
    return s.ball ? value(*s.ball) : 0.0;
}

const std::vector<std::pair<std::string, CaseValue>>& case_parameters() {
    static const std::vector<std::pair<std::string, CaseValue>> parameters = {
        {"ball_mass", [](const Scene& s) { return of_ball(s, [](const BallSpec& b) { return b.mass; }); }},
        {"ball_radius", [](const Scene& s) { return of_ball(s, [](const BallSpec& b) { return b.radius; }); }},
        {"ball_x", [](const Scene& s) { return of_ball(s, [](const BallSpec& b) { return b.position.x(); }); }},
        {"ball_y", [](const Scene& s) { return of_ball(s, [](const BallSpec& b) { return b.position.y(); }); }},
        {"ball_z", [](const Scene& s) { return of_ball(s, [](const BallSpec& b) { return b.position.z(); }); }},
        {"ball_vx", [](const Scene& s) { return of_ball(s, [](const BallSpec& b) { return b.velocity.x(); }); }},
        {"ball_vy", [](const Scene& s) { return of_ball(s, [](const BallSpec& b) { return b.velocity.y(); }); }},
        {"ball_vz", [](const Scene& s) { return of_ball(s, [](const BallSpec& b) { return b.velocity.z(); }); }},
        {"contact_stiffness",
         [](const Scene& s) { return of_ball(s, [](const BallSpec& b) { return b.contact_stiffness; }); }},
        {"gravity", [](const Scene& s) { return s.gravity; }},
    };
    return parameters;
}

}  // namespace

double parameter_magnitude(const CaseSpec& c, const std::string& key) {
    for (const auto& [name, value] : scene_parameters())
        if (name == key) {
            double largest = 0;
            for (const auto& t : c.scene.trampolines) largest = std::max(largest, std::abs(value(t)));
            return largest;
        }
    for (const auto& [name, value] : case_parameters())
        if (name == key) return std::abs(value(c.scene));
    throw std::invalid_argument("not a physical parameter: " + key);
}

}  // namespace tramp
