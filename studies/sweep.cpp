#include "studies/sweep.hpp"

#include "runs/engine_factory.hpp"
#include "runs/loop_cost.hpp"
#include "runs/metrics.hpp"
#include "runs/runner.hpp"
#include "runs/step_loop.hpp"
#include "tables/csv.hpp"
#include "truth/convergence.hpp"
#include "truth/truth.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <sstream>

namespace tramp {

namespace {

constexpr int kMaxRepeats = 50;  // of one sweep point (SweepOptions::repeats)

const std::vector<std::string> kMetrics = {"apex_1", "contact_duration_1", "contact_duration_2"};

struct Run {
    Trajectory trajectory;
    double cpu_seconds = 0;  // integration alone (runs/loop_cost.hpp)
    double observe_seconds = 0;  // the observables the metrics below need
};

// The case at another dt and integrator, observed as the metrics need (no energy: no metric of
// the sweep reads it).
Run simulate(const CaseSpec& c, const std::string& engine, const std::string& integrator, double dt, double tolerance) {
    RunSettings settings = c.run;
    settings.dt = dt;
    settings.integrator = integrator;
    settings.tolerance = tolerance;
    auto e = make_engine(engine, c.scene, settings);
    const long steps = std::lround(c.run.duration / dt);
    Run run;
    run.trajectory.reserve(static_cast<std::size_t>(steps) + 1);
    LoopCost cost;
    cost.start();
    step_and_observe(
        *e, steps,
        [&](long) {
            run.trajectory.push_back(sample_of(*e, false));
            cost.end_part(LoopPart::observation);
            return true;
        },
        &cost);
    cost.stop();
    run.cpu_seconds = cost.seconds(LoopPart::integration);
    run.observe_seconds = cost.seconds(LoopPart::observation);
    return run;
}

// The converged reference: the case's truth (truth/truth.hpp), its predictable apex_1 and
// contact_duration_1 and contact_duration_2, and its ball height for the trajectory error.
struct Reference {
    std::map<std::string, Extrapolation> metrics;
    double grid_dt = 0;  // trajectories are compared at multiples of this (s)
    double window_end = 0;  // up to the second touch: later paths may part chaotically (s)
    const CaseTruth* truth = nullptr;  // z(t) of its finest run
    double z_error = 0;  // RMS change of z between its two finest runs (m)
};

Reference reference_of(const CaseSpec& c, const CaseTruth& truth) {
    Reference r;
    for (const auto& name : kMetrics)
        if (const TruthMetric* m = truth.find(name); m && m->predictable)
            r.metrics[name] = {m->value, m->error_estimate, m->observed_order};
    r.grid_dt = 2 * c.run.dt;
    r.window_end = truth.window_end;
    r.truth = &truth;
    r.z_error = truth.z_error;
    return r;
}

// RMS of the run's z against the reference's, at multiples of grid_dt up to window_end.
double grid_rms(const Reference& ref, const Trajectory& b, std::size_t stride) {
    double sum = 0;
    std::size_t count = 0;
    for (std::size_t j = 0; j * stride < b.size() && static_cast<double>(j) * ref.grid_dt <= ref.window_end + 1e-12;
         ++j) {
        const double d = b[j * stride].position.z() - ref.truth->z_at(static_cast<double>(j) * ref.grid_dt);
        sum += d * d;
        ++count;
    }
    return count ? std::sqrt(sum / static_cast<double>(count)) : 0;
}

void sweep_engine(const CaseSpec& c, const std::string& engine, const std::vector<std::string>& integrators,
                  const std::vector<double>& factors, const SweepOptions& options, const Reference& ref,
                  std::vector<WorkPrecisionRow>& points) {
    double z_scale = 0;
    std::size_t in_window = 0;
    for (std::size_t j = 0; static_cast<double>(j) * ref.grid_dt <= ref.window_end + 1e-12; ++j, ++in_window) {
        const double z = ref.truth->z_at(static_cast<double>(j) * ref.grid_dt);
        z_scale += z * z;
    }
    z_scale = std::sqrt(z_scale / static_cast<double>(std::max<std::size_t>(in_window, 1)));
    const EngineTraits* traits = find_engine(engine);
    for (const auto& integrator : integrators) {
        // A judge that refuses the scene (modal on a damped net) has no point here, as validate skips it.
        if (!engine_refusal(engine, c.scene, integrator, c.run.duration).empty()) continue;
        // An error-controlled scheme chooses its own steps: its points are its tolerances at the
        // case's dt, which only samples. (An engine with no stability estimate, Bullet, takes any dt
        // too, but its step is fixed: it runs the dt ladder.)
        const bool by_tolerance = traits && traits->error_controlled(integrator);
        for (double point : by_tolerance ? options.tolerances : factors) {
            const double dt = by_tolerance ? c.run.dt : c.run.dt * point;
            const double tolerance = by_tolerance ? point : c.run.tolerance;
            if (traits && traits->refuses_unstable_dt &&
                dt > stable_dt(traits->id, c.scene, integrator, c.run.duration))
                continue;  // refused
            Run best;
            best.cpu_seconds = best.observe_seconds = INFINITY;
            // Repeats tame the shared machine's noise: at least options.repeats, and more until
            // they add up to min_repeat_seconds (a quarter second), so a run of a few milliseconds gets tens of tries
            // (min of 3 put seed_drop's contact_substep at 2.8x symplectic_euler's CPU in one
            // sweep; min of 30, 1.6x). A run of a second or more is its own average. Integration
            // and observation are each the least over the repeats (every repeat is the same run).
            double spent = 0;
            for (int r = 0; r < kMaxRepeats && (r == 0 || best.cpu_seconds < 1.0) &&
                 (r < options.repeats || spent < options.min_repeat_seconds);
                 ++r) {
                Run run = simulate(c, engine, integrator, dt, tolerance);
                spent += run.cpu_seconds + run.observe_seconds;
                best.observe_seconds = std::min(best.observe_seconds, run.observe_seconds);
                if (run.cpu_seconds < best.cpu_seconds) {
                    const double observe = best.observe_seconds;
                    best = std::move(run);
                    best.observe_seconds = observe;
                }
            }
            const Metrics m = dynamic_metrics(best.trajectory);
            for (const auto& [name, e] : ref.metrics) {
                const auto value = find_metric(m, name);
                if (!value) continue;
                points.push_back({c.name, engine, integrator, dt, best.cpu_seconds, name, *value,
                                  std::abs(*value - e.value) / std::abs(e.value), e.value, e.error_estimate,
                                  best.observe_seconds, by_tolerance ? tolerance : 0});
            }
            const auto stride = static_cast<std::size_t>(std::llround(ref.grid_dt / dt));
            const double rms = grid_rms(ref, best.trajectory, stride);
            points.push_back({c.name, engine, integrator, dt, best.cpu_seconds, "trajectory_rms", rms, rms / z_scale, 0,
                              ref.z_error / z_scale, best.observe_seconds, by_tolerance ? tolerance : 0});
        }
    }
}

// Whether judge `e` runs on case `c`: on every case unless options.judge_cases names it, and then
// only on the cases named there that list it among their engines (the sweep adds no engine a
// case does not already take).
bool judges_case(const SweepOptions& options, const EngineTraits& e, const CaseSpec& c) {
    for (const auto& [engine, cases] : options.judge_cases)
        if (engine == e.name)
            return std::find(cases.begin(), cases.end(), c.name) != cases.end() && lists_engine(c.engines, e.id);
    return true;
}

}  // namespace

std::vector<WorkPrecisionRow> sweep_case(const CaseSpec& c, const CaseTruth& truth, const SweepOptions& options) {
    std::vector<WorkPrecisionRow> points;
    const Reference ref = reference_of(c, truth);
    for (const EngineTraits& e : kEngines) {
        if (!e.dynamic || lineage_of(e.name)->study || !registration_of(e.id) || !registration_of(e.id)->make) continue;
        if (e.id == EngineId::model) {
            sweep_engine(c, std::string(e.name), options.integrators, options.dt_factors, options, ref, points);
        } else if (options.with_judges && judges_case(options, e, c)) {
            sweep_engine(c, std::string(e.name), e.schemes(), options.judge_dt_factors, options, ref, points);
        }
    }
    return points;
}

std::vector<WorkPrecisionRow> sweep_case(const CaseSpec& c, const std::filesystem::path& cache_dir,
                                         const SweepOptions& options) {
    return sweep_case(c, case_truths({&c}, cache_dir, 1).front(), options);
}

}  // namespace tramp
