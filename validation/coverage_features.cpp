#include "validation/coverage_features.hpp"

#include "core/integrator_names.hpp"
#include "runs/model_paths.hpp"

#include <algorithm>

namespace tramp {

namespace {

// The seed net and ball: core's defaults, as the case tables' defaults are.
const TrampolineSpec kSeedNet{};
const BallSpec kSeedBall{};
const Scene kSeedWorld{};

bool any_net(const CaseSpec& c, const std::function<bool(const TrampolineSpec&)>& has) {
    return std::any_of(c.scene.trampolines.begin(), c.scene.trampolines.end(), has);
}

// The ball's start centre in net t's local frame.
Vec3 ball_start_on(const TrampolineSpec& t, const BallSpec& ball) { return t.to_local(ball.position); }

// Over no net: for every net, the start centre is outside the footprint grown by the radius, so
// the ball does not touch the net where it starts nor straight down along the net's normal.
bool ball_over_no_net(const CaseSpec& c) {
    if (!c.scene.ball) return false;
    const BallSpec& ball = *c.scene.ball;
    return !any_net(c,
                    [&](const TrampolineSpec& t) { return !t.outside_footprint(ball_start_on(t, ball), ball.radius); });
}

// Through a cell: over a net's footprint (no growth), with a radius that fits through its cells.
bool ball_through_a_cell(const CaseSpec& c) {
    if (!c.scene.ball) return false;
    const BallSpec& ball = *c.scene.ball;
    return any_net(c, [&](const TrampolineSpec& t) {
        return !t.outside_footprint(ball_start_on(t, ball)) && t.fits_through_a_cell(ball.radius);
    });
}

bool with_ball(const CaseSpec& c, const std::function<bool(const BallSpec&)>& has) {
    return c.scene.ball && has(*c.scene.ball);
}

std::vector<SceneFeature> make_features() {
    using T = TrampolineSpec;
    using C = CaseSpec;
    using B = BallSpec;
    std::vector<SceneFeature> f = {
        {"n_not_7", [](const C& c) { return any_net(c, [](const T& t) { return t.n != kSeedNet.n; }); }},
        {"spacing", [](const C& c) { return any_net(c, [](const T& t) { return t.spacing != kSeedNet.spacing; }); }},
        {"node_mass",
         [](const C& c) { return any_net(c, [](const T& t) { return t.node_mass != kSeedNet.node_mass; }); }},
        {"stiffness",
         [](const C& c) { return any_net(c, [](const T& t) { return t.stiffness != kSeedNet.stiffness; }); }},
        {"damping_zero", [](const C& c) { return any_net(c, [](const T& t) { return t.damping == 0; }); }},
        {"rest_length_dynamic",
         [](const C& c) { return c.scene.ball && any_net(c, [](const T& t) { return t.rest_length > 0; }); }},
        {"tilt", [](const C& c) { return any_net(c, [](const T& t) { return t.theta_x != 0; }); }},
        {"several_nets", [](const C& c) { return c.scene.trampolines.size() > 1; }},
        {"ball_start_velocity",
         [](const C& c) { return with_ball(c, [](const B& b) { return b.velocity != Vec3::Zero(); }); }},
        {"release_time", [](const C& c) { return with_ball(c, [](const B& b) { return b.release_time > 0; }); }},
        {"ball_over_no_net", ball_over_no_net},
        {"ball_through_a_cell", ball_through_a_cell},
        {"gravity", [](const C& c) { return c.scene.gravity != kSeedWorld.gravity; }},
        {"contact_stiffness",
         [](const C& c) {
             return with_ball(c, [](const B& b) { return b.contact_stiffness != kSeedBall.contact_stiffness; });
         }},
    };
    // The model's code paths as the model runs the case: a `--set model:…` acts on them.
    for (const auto name : kIntegratorNames)
        f.push_back({"integrator_" + std::string(name),
                     [name](const C& c) { return c.as_run_by("model").run.integrator == name; }});
    f.push_back({"fast_path", [](const C& c) {
                     const CaseSpec m = c.as_run_by("model");
                     return model_sweeps_rows(m.scene, m.run);
                 }});
    f.push_back({"two_threads", [](const C& c) {
                     const CaseSpec m = c.as_run_by("model");
                     return model_net_threads(m.scene, m.run) >= 2;
                 }});
    return f;
}

}  // namespace

const std::vector<SceneFeature>& scene_features() {
    static const std::vector<SceneFeature> features = make_features();
    return features;
}

std::vector<std::string> features_of(const CaseSpec& c) {
    std::vector<std::string> names;
    for (const auto& f : scene_features())
        if (f.has(c)) names.push_back(f.name);
    return names;
}

}  // namespace tramp
