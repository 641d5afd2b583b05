// The measurement behind docs/engines.md's statement of `independent`'s static cost rule: for every
// case of a cases folder, each static problem's plan (its slowest and fastest rate, its step
// budget in node-steps), whether the rule admits it, and, where it does, the steps its relaxation
// took, the simulated time and its CPU. A tool, not a test:
// `./build/release/tests/independent/static_cost_measure [CASES_DIR]` (default: cases).
#include "independent/static_problems.hpp"
#include "independent/static_relaxation.hpp"
#include "independent/static_run.hpp"
#include "tables/case_table.hpp"

#include <ctime>
#include <iostream>
#include <optional>

namespace {

double thread_cpu() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

void measure(const std::string& name, const tramp::Scene& scene, tramp::Stage stage) {
    using namespace tramp::independent;
    std::string why;
    const std::optional<tramp::Scene> problem =
        stage == tramp::Stage::rest ? rest_equilibrium_scene(scene) : loaded_equilibrium_scene(scene, why);
    if (!problem) return;
    const RelaxationPlan plan = plan_relaxation(*problem);
    std::cout << name << ',' << tramp::stage_name(stage) << ',' << plan.nodes << ',' << plan.slowest_rate << ','
              << plan.fastest_rate << ',' << plan.step_budget << ',' << double(plan.nodes) * plan.step_budget;
    if (!static_cost_refusal(scene, stage).empty()) {
        std::cout << ",refused,,,\n";
        return;
    }
    const double start = thread_cpu();
    const ResidualTargets targets = residual_targets(plan);
    const Relaxed relaxed = relax(*problem, {targets.error, targets.reported});
    std::cout << ',' << (relaxed.failure.empty() ? "settled" : "failed") << ',' << relaxed.steps << ','
              << relaxed.simulated_seconds << ',' << thread_cpu() - start << '\n';
}

}  // namespace

int main(int argc, char** argv) {
    const tramp::CaseLibrary library = tramp::load_cases(argc > 1 ? argv[1] : "cases");
    std::cout << "case,stage,nodes,slowest_rad_s,fastest_rad_s,step_budget,budget_node_steps,outcome,steps,"
                 "simulated_s,cpu_s\n";
    for (const tramp::CaseSpec& c : library.cases)
        for (const tramp::Stage stage : {tramp::Stage::rest, tramp::Stage::loaded}) measure(c.name, c.scene, stage);
}
