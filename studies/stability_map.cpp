#include "studies/stability_map.hpp"

#include "core/engine_errors.hpp"
#include "core/observables.hpp"
#include "runs/engine_factory.hpp"
#include "runs/parallel.hpp"
#include "runs/step_loop.hpp"
#include "tables/csv.hpp"

#include <cmath>

namespace tramp {

bool runs_stably(const CaseSpec& c, double dt) {
    RunSettings run = c.run;
    run.dt = dt;
    run.enforce_stability_estimate = false;  // the point is to look past the estimate
    try {
        const auto built = make_engine("model", c.scene, run);
        Engine& engine = *built;
        const double e0 = energy(c.scene, engine.state()).total();
        const long steps = std::lround(c.run.duration / dt);
        bool stable = true;
        step_and_observe(engine, steps, [&](long k) {
            if (k == 0 || (k % 16 != 0 && k != steps)) return true;  // a blow-up grows by orders within 16 steps
            const double e = energy(c.scene, engine.state()).total();
            stable = std::isfinite(e) && !(e > e0 + 0.1 * std::abs(e0));
            return stable;
        });
        return stable;
    } catch (const SimulationError&) {
        return false;
    }
}

StabilityRow measure_stability(const CaseSpec& spec, const std::string& integrator, double duration) {
    CaseSpec c = spec;
    c.run.integrator = integrator;
    c.run.duration = duration;
    StabilityRow p{spec.name, integrator, spec.scene.ball ? spec.scene.ball->contact_stiffness : 0.0, spec.run.dt,
                   duration};
    p.dt_estimate = stable_dt(EngineId::model, c.scene, integrator, duration);
    // No estimate (implicit_euler without dashpots or contact): start from the case's dt.
    const double start = std::isfinite(p.dt_estimate) ? p.dt_estimate : spec.run.dt;
    const double cap = std::min(64 * start, duration / 20);
    double stable = std::min(start, cap), unstable = 0;
    while (!runs_stably(c, stable) && stable > 1e-3 * start) {
        unstable = stable;
        stable /= 2;
    }
    if (unstable == 0) {
        unstable = std::min(2 * stable, cap);
        while (unstable < cap && runs_stably(c, unstable)) stable = unstable, unstable = std::min(2 * unstable, cap);
        if (unstable >= cap && runs_stably(c, cap)) {
            p.dt_largest_stable = cap;
            p.capped = true;
            return p;
        }
    }
    while (unstable / stable > 1.01) {
        const double middle = std::sqrt(stable * unstable);
        (runs_stably(c, middle) ? stable : unstable) = middle;
    }
    p.dt_largest_stable = stable;
    return p;
}

double stability_duration(const CaseSpec& c, double node_steps) {
    constexpr double kSeconds = 60;
    const double estimate = stable_dt(EngineId::model, c.scene, c.run.integrator, kSeconds);
    const double dt = std::isfinite(estimate) ? estimate : c.run.dt;
    return c.scene.total_nodes() * kSeconds / dt > node_steps ? c.run.duration : kSeconds;
}

std::vector<StabilityRow> case_stability_map(const std::vector<const CaseSpec*>& cases,
                                             const std::vector<std::string>& integrators, int threads,
                                             Progress* progress) {
    std::vector<StabilityRow> points(cases.size() * integrators.size());
    expect_jobs(progress, static_cast<int>(points.size()));
    parallel_for(static_cast<int>(points.size()), threads, [&](int i) {
        const CaseSpec& c = *cases[i / integrators.size()];
        const ProgressJob shown(progress, c.name + " " + integrators[i % integrators.size()] + " stability");
        points[i] = measure_stability(c, integrators[i % integrators.size()], stability_duration(c));
    });
    return points;
}

std::vector<StabilityRow> stability_map(const CaseSpec& family, const std::vector<std::string>& integrators,
                                        const std::vector<double>& contact_stiffnesses, Progress* progress) {
    std::vector<StabilityRow> points;
    expect_jobs(progress, static_cast<int>(contact_stiffnesses.size() * integrators.size()));
    for (double stiffness : contact_stiffnesses) {
        CaseSpec c = family;
        c.scene.ball->contact_stiffness = stiffness;
        for (const auto& name : integrators) {
            const ProgressJob shown(progress, family.name + " " + name + " k_c " + csv::format_number(stiffness));
            points.push_back(measure_stability(c, name, c.run.duration));
        }
    }
    return points;
}

}  // namespace tramp
