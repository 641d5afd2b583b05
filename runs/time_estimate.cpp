#include "runs/time_estimate.hpp"

#include "core/engine_names.hpp"
#include "runs/engine_factory.hpp"
#include "runs/largest_net.hpp"
#include "runs/relaxation.hpp"
#include "runs/static_problem.hpp"

#include <cmath>
#include <sstream>

namespace tramp {

namespace {

// The steps a relaxation of `problem` takes: the settling estimate, at most its budget.
double relaxation_steps(const Scene& problem, double dt) {
    return std::min(static_cast<double>(relaxation_budget(problem, dt)), relaxation_settling_seconds(problem) / dt);
}

// The node-steps of every stage a run takes: the rest relaxation, the loaded one (with a ball),
// the dynamic run.
double node_steps(const Scene& scene, const RunSettings& run) {
    const Scene rest = rest_problem(scene);
    double total = relaxation_steps(rest, run.dt) * static_cast<double>(rest.total_nodes());
    if (const auto loaded = loaded_problem(scene))
        total += relaxation_steps(*loaded, run.dt) * static_cast<double>(loaded->total_nodes());
    return total + std::round(run.duration / run.dt) * static_cast<double>(scene.total_nodes());
}

}  // namespace

double estimated_run_seconds(const std::string& engine, const Scene& scene, const RunSettings& run) {
    const auto id = engine_id(engine);
    const EngineRegistration* r = id ? registration_of(*id) : nullptr;
    if (!r || !r->node_step_seconds) return 0;
    const double per_unit = r->node_step_seconds(scene, run.integrator);
    // An engine observing its own run runs the dynamic stage alone, priced per node-second.
    if (r->observe_dynamic) return static_cast<double>(scene.total_nodes()) * run.duration * per_unit;
    return r->make ? node_steps(scene, run) * per_unit : 0;
}

std::string time_refusal(const std::string& engine, const Scene& scene, const RunSettings& run, double limit_seconds) {
    const double seconds = estimated_run_seconds(engine, scene, run);
    if (seconds <= limit_seconds) return {};
    const int fits = largest_n_within(
        scene, [&](const Scene& smaller) { return estimated_run_seconds(engine, smaller, run); }, limit_seconds);
    std::ostringstream why;
    why.precision(3);
    why << "engine " << engine << " would take about " << seconds << " s of CPU for " << scene.total_nodes()
        << " nodes (its relaxations and " << std::lround(run.duration / run.dt) << " steps), more than the "
        << limit_seconds << " s limit; ";
    if (fits >= 3)
        why << "the largest n that fits is " << fits;
    else
        why << "not even n = 3 fits";
    why << " (--allow-slow runs it anyway)";
    return why.str();
}

}  // namespace tramp
