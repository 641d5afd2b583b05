#include "validation/coverage_features.hpp"

#include "core/integrator_names.hpp"
#include "runs/model_paths.hpp"
#include "tables/coverage_table.hpp"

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

// A feature of the scene as written, the same for every engine.
SceneFeature of_scene(std::string name, std::function<bool(const CaseSpec&)> has) {
    return {std::move(name), [has](const CaseSpec& c, const EngineTraits&) { return has(c); }};
}

std::vector<SceneFeature> material_features() {
    using T = TrampolineSpec;
    using C = CaseSpec;
    using B = BallSpec;
    return {
        of_scene("n_not_7", [](const C& c) { return any_net(c, [](const T& t) { return t.n != kSeedNet.n; }); }),
        of_scene("spacing",
                 [](const C& c) { return any_net(c, [](const T& t) { return t.spacing != kSeedNet.spacing; }); }),
        of_scene("node_mass",
                 [](const C& c) { return any_net(c, [](const T& t) { return t.node_mass != kSeedNet.node_mass; }); }),
        of_scene("stiffness",
                 [](const C& c) { return any_net(c, [](const T& t) { return t.stiffness != kSeedNet.stiffness; }); }),
        of_scene("damping_zero", [](const C& c) { return any_net(c, [](const T& t) { return t.damping == 0; }); }),
        of_scene("rest_length_dynamic",
                 [](const C& c) { return c.scene.ball && any_net(c, [](const T& t) { return t.rest_length > 0; }); }),
        of_scene("tilt", [](const C& c) { return any_net(c, [](const T& t) { return t.theta_x != 0; }); }),
        of_scene(
            "translation",
            [](const C& c) { return any_net(c, [](const T& t) { return t.translation != kSeedNet.translation; }); }),
        of_scene("several_nets", [](const C& c) { return c.scene.trampolines.size() > 1; }),
        of_scene("ball_start_velocity",
                 [](const C& c) { return with_ball(c, [](const B& b) { return b.velocity != Vec3::Zero(); }); }),
        of_scene("release_time",
                 [](const C& c) { return with_ball(c, [](const B& b) { return b.release_time > 0; }); }),
        of_scene("ball_mass",
                 [](const C& c) { return with_ball(c, [](const B& b) { return b.mass != kSeedBall.mass; }); }),
        of_scene("ball_radius",
                 [](const C& c) { return with_ball(c, [](const B& b) { return b.radius != kSeedBall.radius; }); }),
        of_scene("ball_over_no_net", ball_over_no_net),
        of_scene("ball_through_a_cell", ball_through_a_cell),
        of_scene("gravity", [](const C& c) { return c.scene.gravity != kSeedWorld.gravity; }),
        of_scene("contact_stiffness",
                 [](const C& c) {
                     return with_ball(c, [](const B& b) { return b.contact_stiffness != kSeedBall.contact_stiffness; });
                 }),
    };
}

// integrator_<name>: the case's integrator as the engine runs it; an engine that does not offer
// the scheme (its traits) never runs it.
SceneFeature integrator_feature(std::string_view scheme) {
    return {"integrator_" + std::string(scheme),
            [scheme](const CaseSpec& c, const EngineTraits& e) {
                return e.integrator(scheme) && c.as_run_by(std::string(e.name)).run.integrator == scheme;
            },
            [scheme](const EngineTraits& e) -> std::string {
                if (e.integrator(scheme)) return {};
                return std::string(kNotApplicable) + std::string(e.name) + " does not run " + std::string(scheme) +
                    (e.own_step.empty() ? "" : " (it runs its own " + std::string(e.own_step) + " step)");
            }};
}

// A code path of the model's own (runs/model_paths.hpp): no other engine has it.
std::string models_own(const EngineTraits& e, std::string_view what) {
    if (e.id == EngineId::model) return {};
    return std::string(kNotApplicable) + std::string(what) + " is a code path of the model's own";
}

std::vector<SceneFeature> make_features() {
    std::vector<SceneFeature> f = material_features();
    for (const auto name : kIntegratorNames) f.push_back(integrator_feature(name));
    f.push_back({"fast_path",
                 [](const CaseSpec& c, const EngineTraits&) {
                     const CaseSpec m = c.as_run_by("model");
                     return model_sweeps_rows(m.scene, m.run);
                 },
                 [](const EngineTraits& e) { return models_own(e, "the row sweep"); }});
    f.push_back({"two_threads",
                 [](const CaseSpec& c, const EngineTraits&) {
                     const CaseSpec m = c.as_run_by("model");
                     return model_net_threads(m.scene, m.run) >= 2;
                 },
                 [](const EngineTraits& e) { return models_own(e, "a net split between threads"); }});
    return f;
}

}  // namespace

const std::vector<SceneFeature>& scene_features() {
    static const std::vector<SceneFeature> features = make_features();
    return features;
}

std::vector<const EngineTraits*> covered_engines() {
    std::vector<const EngineTraits*> engines;
    for (const EngineTraits& e : kEngines) {
        const Lineage* l = lineage_of(e.name);
        if (e.dynamic && l && !l->study) engines.push_back(&e);
    }
    return engines;
}

std::vector<std::string> features_of(const CaseSpec& c, const EngineTraits& engine) {
    std::vector<std::string> names;
    for (const auto& f : scene_features())
        if (f.reason_not_applicable(engine).empty() && f.has(c, engine)) names.push_back(f.name);
    return names;
}

}  // namespace tramp
