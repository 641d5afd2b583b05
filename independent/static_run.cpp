#include "independent/static_run.hpp"

#include "core/metric_families.hpp"
#include "independent/measures.hpp"
#include "independent/net_layout.hpp"
#include "independent/observation.hpp"
#include "independent/static_problems.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

namespace tramp::independent {

namespace {

// The problem of `stage`, or nothing with `why`.
std::optional<Scene> problem_of(const Scene& scene, Stage stage, std::string& why) {
    if (stage == Stage::rest) return rest_equilibrium_scene(scene);
    return loaded_equilibrium_scene(scene, why);
}

// rest_sag / loaded_sag = min_i (X_i − X_flat,i)·n̂ over the net's nodes, ball_rest_z = (C − P)·n̂.
std::vector<NamedValue> static_metrics(const Scene& problem, const StateVector& y) {
    const NetLayout layout = lay_out(problem);
    const Eigen::Vector3d normal = layout.frames.front().rotation.col(2);
    double sag = INFINITY;
    for (int i = 0; i < layout.nodes; ++i) sag = std::min(sag, (point(y, 3 * i) - layout.flat.col(i)).dot(normal));
    if (!problem.ball) return {{metric_name(MetricFamilyId::rest_sag), sag}};
    const Eigen::Vector3d centre = point(y, StateLayout{layout.nodes}.ball_offset());
    return {{metric_name(MetricFamilyId::loaded_sag), sag},
            {metric_name(MetricFamilyId::ball_rest_z), (centre - layout.frames.front().centre).dot(normal)}};
}

}  // namespace

ResidualTargets residual_targets(const RelaxationPlan& plan) {
    const double reported = std::max(kReportedResidual, plan.residual_floor / plan.force_scale);
    return {std::max(kErrorResidual, 100 * reported), reported};
}

OwnStaticStage observe_static(const Scene& scene, Stage stage) {
    OwnStaticStage result;
    std::string why;
    const std::optional<Scene> problem = problem_of(scene, stage, why);
    if (!problem) {
        result.note = "not defined: " + why;
        return result;
    }
    if (const std::string refused = static_cost_refusal(scene, stage); !refused.empty()) {
        result.note = "not computed: " + refused;
        return result;
    }
    const ResidualTargets targets = residual_targets(plan_relaxation(*problem));
    const Relaxed relaxed = relax(*problem, {targets.error, targets.reported});
    if (!relaxed.failure.empty()) {
        result.failure = relaxed.failure;
        return result;
    }
    const std::vector<NamedValue> looser = static_metrics(*problem, relaxed.states.front());
    const std::vector<NamedValue> reported = static_metrics(*problem, relaxed.states.back());
    for (std::size_t m = 0; m < reported.size(); ++m)
        result.measures.push_back({reported[m].name, reported[m].value, std::abs(reported[m].value - looser[m].value)});
    return result;
}

std::string static_cost_refusal(const Scene& scene, Stage stage) {
    std::string why;
    const std::optional<Scene> problem = problem_of(scene, stage, why);
    if (!problem) return {};
    const RelaxationPlan plan = plan_relaxation(*problem);
    const double node_steps = static_cast<double>(plan.nodes) * plan.step_budget;
    if (node_steps <= kMostStaticNodeSteps) return {};
    std::ostringstream refusal;
    refusal << "its static cost rule admits at most " << kMostStaticNodeSteps << " node-steps (nodes × the steps "
            << "its relaxation may take); the " << stage_name(stage) << " problem has " << plan.nodes << " nodes × "
            << plan.step_budget << " steps = " << node_steps;
    return refusal.str();
}

}  // namespace tramp::independent
