#include "truth/derived_tolerance.hpp"

#include "core/metric_families.hpp"
#include "core/observables.hpp"
#include "runs/engine_factory.hpp"
#include "runs/metrics.hpp"
#include "runs/runner.hpp"
#include "runs/step_loop.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace tramp {

namespace {

double round_up(double v) {
    if (!(v > 0)) return 0;
    const double scale = std::pow(10.0, std::floor(std::log10(v)) - 1);
    return std::ceil(v / scale * (1 - 1e-12)) * scale;
}

std::string text(double v, int digits = 3) {
    char buffer[40];
    std::snprintf(buffer, sizeof buffer, "%.*g", digits, v);
    return buffer;
}

// The case's dynamic metrics from one run of `engine` at `dt` with `integrator`, sampled as every
// run is (runner.hpp); `located` says whether the engine located its contact changes inside the
// step (then a contact duration is not rounded to the step).
Metrics metrics_at(const CaseSpec& c, const std::string& engine, double dt, const std::string& integrator,
                   bool* located = nullptr) {
    RunSettings run = c.run;
    run.dt = dt;
    run.integrator = integrator;
    auto e = make_engine(engine, c.scene, run);
    const long steps = std::lround(run.duration / dt);
    Trajectory t;
    t.reserve(static_cast<std::size_t>(steps) + 1);
    step_and_observe(*e, steps, [&](long) {
        t.push_back(sample_of(*e));
        return true;
    });
    if (located)
        *located = std::any_of(t.begin(), t.end(), [](const Sample& s) { return !std::isnan(s.contact_change_time); });
    Metrics m = dynamic_metrics(t);
    if (c.scene.ball) m.push_back(passage_metric(t));
    return m;
}

// The four runs a tolerance is derived from: at the case's dt, and the engine's own step
// (the substep of contact_substep) halved twice with the scheme it runs there.
struct Ladder {
    Metrics actual, f1, f2, f4;
    double step = 0;
    int order = 1;
    bool located = false;  // the engine located its contact changes inside the step
};

// One metric's tolerance from the ladder: the distance to the truth at dt, and a tolerance of
// kToleranceMultiple times the ladder's error estimate plus the truth's own, or why not.
DerivedTolerance derive_one(const CaseSpec& c, const TruthMetric& m, const Ladder& l) {
    DerivedTolerance d;
    d.metric = m.name;
    d.truth = m.value;
    d.truth_error = m.error_estimate;
    d.value = find_metric(l.actual, m.name);
    const auto a = find_metric(l.f1, m.name), b = find_metric(l.f2, m.name), q = find_metric(l.f4, m.name);
    const MetricFamily& family = *parse_metric(m.name)->family;  // a metric the truth judges
    const bool integer = family.tolerance == ToleranceRule::equal;
    const bool relative = family.tolerance == ToleranceRule::relative;
    d.kind = relative ? CheckKind::rel : CheckKind::abs;
    if (!d.value || !a || !b || !q) {
        d.why = "not produced at " + std::string(!d.value ? "dt" : !a ? "its step" : !b ? "its step/2" : "its step/4");
        return d;
    }
    const int p = l.order;
    const double factor = std::exp2(p) / (std::exp2(p) - 1);
    d.distance = std::abs(*d.value - m.value);
    if (relative && m.value != 0) *d.distance /= std::abs(m.value);
    if (integer) {  // equal or not
        d.tolerance = 0;
        return d;
    }
    d.limit = *q + (*q - *b) / (std::exp2(p) - 1);
    d.limit_distance = std::abs(*d.limit - m.value) / (relative && m.value != 0 ? std::abs(m.value) : 1.0);
    const bool duration = family.kind == MetricKind::duration;
    const double c1 = *b - *a, c2 = *q - *b;
    // A duration counted in whole samples is known to a step at best; one located inside the
    // step is not.
    const bool sampled_duration = duration && !l.located;
    const double estimate = std::max(std::max(std::abs(c1), std::abs(c2)) * factor, sampled_duration ? c.run.dt : 0.0);
    d.figures = "ladder " + text(*a, 9) + " " + text(*b, 9) + " " + text(*q, 9) + " at step " + text(l.step) + ", p " +
        std::to_string(p) + ", E " + text(estimate);
    const bool sampled = sampled_duration && std::max(std::abs(c1), std::abs(c2)) <= 2 * l.step;
    if (!sampled && !(std::abs(c2) <= 2 * std::abs(c1))) {
        d.why = "not converging at dt: " + text(*a, 6) + ", " + text(*b, 6) + ", " + text(*q, 6) +
            " at its step, /2, /4 (truth " + text(m.value, 6) + ")";
        return d;
    }
    if (relative && estimate > kUnresolvedFraction * std::abs(m.value)) {
        d.why = "estimated error " + text(estimate / std::abs(m.value), 2) + " of the value at dt (" +
            text(*d.value, 6) + ", at dt/2 " + text(*b, 6) + ", truth " + text(m.value, 6) + ")";
        return d;
    }
    double tolerance = kToleranceMultiple * estimate + m.error_estimate;
    if (relative) tolerance /= std::abs(m.value);
    d.tolerance = round_up(tolerance);
    return d;
}

}  // namespace

EngineTolerances derive_tolerances(const CaseSpec& c, const std::string& engine, const CaseTruth& truth) {
    EngineTolerances result;
    result.engine = engine;
    // The order of the engine's scheme, and the scheme and step the ladder halves, from its traits
    // (core/engine_names.hpp): a scheme that substeps is halved at its substep with the scheme it
    // runs there.
    const EngineTraits* traits = find_engine(engine);
    std::string scheme = c.run.integrator;
    Ladder ladder;
    ladder.step = c.run.dt;
    const IntegratorTraits* offered = traits ? traits->integrator(scheme) : nullptr;
    if (offered && !offered->substep_scheme.empty()) {
        scheme = offered->substep_scheme;
        ladder.step = c.run.dt / registration(engine).substeps(c.scene, c.run.dt, c.run.integrator);
    }
    try {
        ladder.actual = metrics_at(c, engine, c.run.dt, c.run.integrator, &ladder.located);
        ladder.f1 = ladder.step == c.run.dt && scheme == c.run.integrator ? ladder.actual
                                                                          : metrics_at(c, engine, ladder.step, scheme);
        ladder.f2 = metrics_at(c, engine, ladder.step / 2, scheme);
        ladder.f4 = metrics_at(c, engine, ladder.step / 4, scheme);
    } catch (const std::exception& e) {
        result.refused = e.what();
        return result;
    }
    ladder.order = traits ? traits->order(scheme) : 1;
    for (const TruthMetric& m : truth.metrics)
        if (m.predictable) result.rows.push_back(derive_one(c, m, ladder));
    return result;
}

}  // namespace tramp
