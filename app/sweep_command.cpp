// tramp sweep: speed against error — every integrator over a dt ladder against converged
// references (OUT/work_precision.csv) — and the stability map: the largest stable dt of every case
// and integrator over the estimate, and of the seed drop against contact stiffness
// (OUT/stability_map.csv).
#include "app/commands.hpp"
#include "app/numeric_flag.hpp"
#include "app/progress.hpp"
#include "core/input_error.hpp"
#include "core/integrator_names.hpp"
#include "runs/parallel.hpp"
#include "runs/runner.hpp"
#include "studies/stability_map.hpp"
#include "studies/sweep.hpp"
#include "tables/case_table.hpp"
#include "tables/output_paths.hpp"

#include <iostream>
#include <memory>

namespace tramp::app {

namespace {

struct SweepCommandOptions {
    CaseSelection selection;
    int jobs = 2;
    std::string out = "out";
};

int sweep(const SweepCommandOptions& o) {
    std::vector<Override> overrides;
    for (const auto& text : o.selection.overrides) {
        overrides.push_back(parse_override(text));
        // The sweep runs the model alone, so a scope has no other engine to leave as written.
        if (!overrides.back().engine.empty())
            throw InputError("--set " + text + ": sweep takes no engine's --set (it runs the model alone)");
    }
    const CaseLibrary library = load_cases(o.selection.cases_dir, overrides, o.selection.case_names);
    // Without --case: the seed cases with a ball, the ones whose bounces the sweep measures.
    std::vector<const CaseSpec*> cases;
    for (const auto& c : library.cases)
        if (!o.selection.case_names.empty() || (c.has_tag("seed") && c.scene.ball)) cases.push_back(&c);
    prepare_output_folder(o.out);
    // One converged truth per distinct physics, shared by the cases that have it (cached in OUT/converged).
    ProgressLine progress;
    const std::vector<CaseTruth> truths = case_truths(cases, output_path(o.out, {"converged"}), o.jobs, &progress);
    std::vector<std::vector<WorkPrecisionRow>> per_case(cases.size());
    progress.expect(static_cast<int>(cases.size()));
    parallel_for(static_cast<int>(cases.size()), o.jobs, [&](int i) {
        const ProgressJob shown(&progress, cases[i]->name + " sweep");
        per_case[i] = sweep_case(*cases[i], truths[static_cast<std::size_t>(i)], SweepOptions{});
    });
    std::vector<WorkPrecisionRow> points;
    for (auto& p : per_case) points.insert(points.end(), p.begin(), p.end());
    write_work_precision(output_path(o.out, {"work_precision.csv"}), points);
    // The stability map: every case (the named ones, else all of cases.csv) on every integrator,
    // then the family: seed_drop started 0.2 m above the net, 0.6 s, when it is there.
    std::vector<const CaseSpec*> mapped;
    for (const auto& c : library.cases) mapped.push_back(&c);
    auto map = case_stability_map(mapped, integrator_names(), o.jobs, &progress);
    for (const auto& c : library.cases)
        if (c.name == "seed_drop" && c.scene.ball) {
            CaseSpec family = c;
            family.name = "seed_drop_near";
            family.scene.ball->position.z() = family.scene.ball->radius + 0.2;
            family.run.duration = 0.6;
            for (const auto& p : stability_map(family, integrator_names(), {1e4, 1e5, 1e6, 1e7}, &progress))
                map.push_back(p);
        }
    progress.finish();
    write_stability_map(output_path(o.out, {"stability_map.csv"}), map);
    std::cout << "wrote " << output_path(o.out, {"stability_map.csv"}).string() << " (" << map.size() << " points)\n";
    for (const auto& integrator : integrator_names()) {
        const StabilityRow* loosest = nullptr;
        for (const auto& p : map)
            if (p.integrator == integrator && (!loosest || p.ratio() > loosest->ratio())) loosest = &p;
        if (loosest)
            std::cout << "  " << integrator << ": loosest largest stable dt / estimate "
                      << (loosest->capped ? ">= " : "") << loosest->ratio() << " (" << loosest->case_name << ")\n";
    }
    std::cout << "wrote " << output_path(o.out, {"work_precision.csv"}).string() << " (" << points.size() << " points, "
              << cases.size() << " cases; cost cpu_seconds = integration alone, observe_seconds beside it)\n";
    return 0;
}

}  // namespace

Command add_sweep_command(CLI::App& app) {
    auto options = std::make_shared<SweepCommandOptions>();
    CLI::App* command =
        app.add_subcommand("sweep", "integrators × dt ladder against converged references: work_precision.csv");
    add_case_selection(*command, options->selection);
    command->add_option("-j,--jobs", options->jobs, "cases run in parallel")
        ->check(whole_number_from(1))
        ->capture_default_str();
    command->add_option("--out", options->out, "output folder")->capture_default_str();
    return {command, [options] { return sweep(*options); }};
}

}  // namespace tramp::app
