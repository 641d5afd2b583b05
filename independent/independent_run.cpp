#include "independent/independent_run.hpp"

#include "core/metric_families.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace tramp::independent {

namespace {

int node_count(const Scene& scene) {
    int nodes = 0;
    for (const TrampolineSpec& t : scene.trampolines) nodes += t.n * t.n;
    return nodes;
}

const NamedValue* find(const std::vector<NamedValue>& metrics, const std::string& name) {
    for (const NamedValue& m : metrics)
        if (m.name == name) return &m;
    return nullptr;
}

}  // namespace

SingleRun run_once(const Scene& scene, double duration, Tolerances tolerances) {
    const NetLayout layout = lay_out(scene);
    const std::optional<Ball> ball = scene.ball
        ? std::optional<Ball>(Ball{scene.ball->mass, scene.ball->radius, scene.ball->contact_stiffness})
        : std::nullopt;
    Observer observer(layout, ball, scene.gravity);
    SingleRun run;
    run.count = integrate_with_events(scene, duration, tolerances, observer);
    run.metrics = observer.finish(duration, run.count.final_state);
    return run;
}

namespace {

// The scene with the ball's start moved by kStartNudge along x, y and z.
Scene nudged(Scene scene) {
    if (scene.ball) scene.ball->position += Vec3::Constant(kStartNudge);
    return scene;
}

double change(const NamedValue& m, const std::vector<NamedValue>& other) {
    const NamedValue* o = find(other, m.name);
    return o ? std::abs(m.value - o->value) : INFINITY;
}

}  // namespace

OwnObservation observe(const Scene& scene, const RunSettings& settings) {
    const SingleRun reported = run_once(scene, settings.duration, kReportedTolerances);
    const SingleRun looser = run_once(scene, settings.duration, kErrorTolerances);
    const SingleRun moved = run_once(nudged(scene), settings.duration, kReportedTolerances);
    OwnObservation observation;
    observation.steps = reported.count.steps;
    for (const NamedValue& m : reported.metrics) {
        double error = std::max(change(m, looser.metrics), change(m, moved.metrics));
        // A contact duration's two ends are each located to kEventPrecision.
        if (const auto name = parse_metric(m.name); name && name->is(MetricFamilyId::contact_duration))
            error += 2 * kEventPrecision;
        observation.measures.push_back({m.name, m.value, error});
    }
    return observation;
}

std::string cost_refusal(const Scene& scene, const std::string&, double duration_s) {
    const double node_seconds = node_count(scene) * duration_s;
    if (node_seconds <= kMostNodeSeconds) return {};
    std::ostringstream why;
    why << "its cost rule admits at most " << kMostNodeSeconds << " node-seconds (nodes × simulated seconds); this "
        << "case has " << node_count(scene) << " nodes × " << duration_s << " s = " << node_seconds;
    return why.str();
}

}  // namespace tramp::independent
