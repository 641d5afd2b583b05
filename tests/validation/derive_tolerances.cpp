// The measurements behind the tolerances of cases/checks.csv against `converged` (cases/README.md).
// A tool, not a test: it prints, per case and engine, every predictable metric of the converged
// truth, the engine's value at the case's dt and at dt/2, the engine's own discretisation error
// estimated from those two runs and its scheme's order p,
//
//     E = max(|f(dt) − f(dt/2)|, |f(dt/2) − f(dt/4)|) · 2^p / (2^p − 1)
//
// (at least dt for a contact duration), the tolerance derived from it, T = 3·E + E_truth
// (rounded up to two digits), and the actual distance |f(dt) − truth| as a fraction of T. A
// metric gets a row only where the estimate bounds something: the engine converging on it (its
// change from dt/2 to dt/4 at most twice the one from dt to dt/2) and E at most 10% of the value.
// contact_substep's ladder is velocity Verlet at its contact substep (below). With --csv it
// prints the checks.csv rows instead.
//
//     build/release/tests/validation/derive_tolerances [--csv] [--engine E]... [case]...
//
// Without cases: every case of cases/cases.csv with a ball that a check names; without --engine:
// each case's engines column (dynamic engines only).
#include "model/contact_substep.hpp"
#include "model/integrator.hpp"
#include "suite/case_table.hpp"
#include "suite/checks.hpp"
#include "suite/engine_factory.hpp"
#include "suite/horizon.hpp"
#include "suite/metrics.hpp"
#include "suite/output_paths.hpp"
#include "suite/parallel.hpp"
#include "suite/runner.hpp"
#include "suite/truth.hpp"
#include "tests/validation/validation_run.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>

namespace tramp {
namespace {

// The order of an engine's scheme at the integrator the case names: the model's integrators state
// theirs (model/); Bullet's deformable solver and MuJoCo's Euler are first order, MuJoCo's RK4
// fourth (docs/engines.md).
int scheme_order(const std::string& engine, const std::string& integrator) {
    if (engine == "model") return make_integrator(integrator)->order();
    if (engine == "mujoco" && integrator == "rk4") return 4;
    return 1;
}

// The multiple of the engine's own error estimate a check allows: the estimate assumes the
// engine is in its asymptotic range at dt; a factor 3 covers a pre-asymptotic step (the error of
// one run is then not yet c·dt^p) without letting a bias of the size of the error itself pass.
constexpr double kMultiple = 3;
// An engine whose estimated error at its dt exceeds this fraction of the value does not resolve
// the metric at that dt (its phases split or merge): no check, the row is listed as omitted.
constexpr double kUnresolved = 0.1;

double round_up(double v) {
    if (!(v > 0)) return 0;
    const double scale = std::pow(10.0, std::floor(std::log10(v)) - 1);
    return std::ceil(v / scale * (1 - 1e-12)) * scale;
}

std::string text(double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.2g", v);
    return buffer;
}

Metrics dynamic_run(const CaseSpec& c, const std::string& engine, double dt, const std::string& integrator) {
    CaseSpec at = c;
    at.run.dt = dt;
    at.run.integrator = integrator;
    auto e = make_engine(engine, at.scene, at.run);
    const long steps = std::lround(at.run.duration / dt);
    Trajectory t;
    auto sample = [&] {
        const State& s = e->state();
        const ContactCount contacts = e->contacts();
        t.push_back({s.time, s.ball_position, s.ball_velocity, contacts.nodes, contacts.first_trampoline,
                     energy(e->scene(), s).total(), ball_behind_net(e->scene(), s)});
    };
    sample();
    for (long k = 0; k < steps; ++k) {
        e->step();
        sample();
    }
    Metrics m = dynamic_metrics(t);
    if (at.scene.ball) m.push_back(passage_metric(t));
    return m;
}

int main_(int argc, char** argv) {
    bool as_csv = false;
    std::vector<std::string> engines, names;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--csv")) as_csv = true;
        else if (!std::strcmp(argv[i], "--engine") && i + 1 < argc) engines.push_back(argv[++i]);
        else names.push_back(argv[i]);
    }
    const CaseLibrary library = load_cases(kValidationCases);
    const std::vector<CheckSpec> checks = load_checks(kValidationCases / "checks.csv", library);
    std::vector<const CaseSpec*> cases;
    for (const auto& c : library.cases) {
        const bool named = names.empty() ? std::any_of(checks.begin(), checks.end(), [&](const CheckSpec& k) { return k.case_name == c.name; })
                                         : std::find(names.begin(), names.end(), c.name) != names.end();
        if (named && c.scene.ball) cases.push_back(&c);
    }
    const std::vector<CaseTruth> truths = case_truths(cases, output_path(kValidationRun, {"converged"}), 2);

    struct Job {
        const CaseSpec* spec;
        const CaseTruth* truth;
        std::string engine;
        std::vector<std::string> lines;
    };
    std::vector<Job> jobs;
    for (std::size_t i = 0; i < cases.size(); ++i)
        for (const auto& e : engines.empty() ? cases[i]->engines : engines)
            if (e != "exact") jobs.push_back({cases[i], &truths[i], e, {}});
    parallel_for(static_cast<int>(jobs.size()), 2, [&](int j) {
        Job& job = jobs[static_cast<std::size_t>(j)];
        const CaseSpec& c = *job.spec;
        // The engine's own ladder: its scheme at dt, dt/2, dt/4. contact_substep resolves contact
        // with velocity Verlet at its substep whatever dt is (ω_c·dt_sub ≤ 0.1), so halving dt
        // tells nothing about its contact error: its ladder is velocity Verlet at the substep.
        std::string scheme = c.run.integrator;
        double step = c.run.dt;
        if (job.engine == "model" && scheme == "contact_substep") {
            scheme = "velocity_verlet";
            step = c.run.dt / ContactSubstep::substeps(c.scene, c.run.dt);
        }
        Metrics actual, at_dt, at_half, at_quarter;
        try {
            actual = dynamic_run(c, job.engine, c.run.dt, c.run.integrator);
            at_dt = step == c.run.dt ? actual : dynamic_run(c, job.engine, step, scheme);
            at_half = dynamic_run(c, job.engine, step / 2, scheme);
            at_quarter = dynamic_run(c, job.engine, step / 4, scheme);
        } catch (const std::exception& e) {
            job.lines.push_back("# " + c.name + " " + job.engine + ": omitted: " + e.what());
            return;
        }
        const int p = scheme_order(job.engine, scheme);
        const double factor = std::exp2(p) / (std::exp2(p) - 1);
        for (const TruthMetric& m : job.truth->metrics) {
            if (!m.predictable) continue;
            const auto value = find_metric(actual, m.name);
            const auto a = find_metric(at_dt, m.name), b = find_metric(at_half, m.name), q = find_metric(at_quarter, m.name);
            char line[512];
            if (!value || !a || !b || !q) {
                std::snprintf(line, sizeof line, "# %s %s %s: omitted, not produced at %s", c.name.c_str(), job.engine.c_str(),
                              m.name.c_str(), !value ? "dt" : !a ? "step" : !b ? "step/2" : "step/4");
                job.lines.push_back(line);
                continue;
            }
            const bool integer = m.name.rfind("touch_", 0) == 0 || m.name == "passed_through";
            const bool relative = !integer && m.name != "max_energy_gain";
            const bool duration = m.name.rfind("contact_duration_", 0) == 0;
            // The engine's changes over its ladder. A duration is a difference of two sample
            // times, each up to one step after its event: whatever the order, it is off by up to
            // dt, so dt is the least its error can be.
            const double c1 = *b - *a, c2 = *q - *b;
            const double estimate = std::max(std::max(std::abs(c1), std::abs(c2)) * factor, duration ? c.run.dt : 0.0);
            const double distance = std::abs(*value - m.value);
            if (integer) {   // equal or not: tolerance 0
                if (as_csv)
                    std::snprintf(line, sizeof line, "%s%s,%s,converged,%s,0,abs", distance == 0 ? "" : "# differs: ",
                                  c.name.c_str(), m.name.c_str(), job.engine.c_str());
                else
                    std::snprintf(line, sizeof line, "%s %s %s: truth %g, dt %g%s", c.name.c_str(), job.engine.c_str(),
                                  m.name.c_str(), m.value, *value, distance == 0 ? "" : "   # differs from the truth");
                job.lines.push_back(line);
                continue;
            }
            // The estimate bounds something only where the engine is converging on the metric:
            // the change from step/2 to step/4 at most twice the one before (a first-order scheme
            // halves it; more than doubling means the engine has not begun to converge), or, for
            // a duration, every change within two steps (its sampling rules it, not its order).
            const double observed = std::log2(std::abs(c1) / std::abs(c2));
            const bool sampled = duration && std::max(std::abs(c1), std::abs(c2)) <= 2 * step;
            const bool asymptotic = sampled || std::abs(c2) <= 2 * std::abs(c1);
            if (!asymptotic) {
                std::snprintf(line, sizeof line,
                              "# %s %s %s: omitted, not converging at dt: %.6g, %.6g, %.6g at step, step/2, step/4 (order %.2g, "
                              "truth %.6g)",
                              c.name.c_str(), job.engine.c_str(), m.name.c_str(), *a, *b, *q, observed, m.value);
                job.lines.push_back(line);
                continue;
            }
            if (relative && estimate > kUnresolved * std::abs(m.value)) {
                std::snprintf(line, sizeof line, "# %s %s %s: omitted, estimated error %s of the value at dt (%g, step/2 %g, truth %g)",
                              c.name.c_str(), job.engine.c_str(), m.name.c_str(), text(estimate / std::abs(m.value)).c_str(), *value,
                              *b, m.value);
                job.lines.push_back(line);
                continue;
            }
            double tolerance = kMultiple * estimate + m.error_estimate;
            if (relative) tolerance /= std::abs(m.value);
            tolerance = round_up(tolerance);
            const double measured = relative ? distance / std::abs(m.value) : distance;
            if (as_csv)
                std::snprintf(line, sizeof line, "%s%s,%s,converged,%s,%s,%s", measured <= tolerance ? "" : "# fails: ",
                              c.name.c_str(), m.name.c_str(), job.engine.c_str(), text(tolerance).c_str(), relative ? "rel" : "abs");
            else
                std::snprintf(line, sizeof line,
                              "%s %s %s: truth %.9g ± %.2g, dt %.9g, ladder %.9g %.9g %.9g, p %d, E %.2g, tolerance %s %s, distance %.2g (%.2f of it)",
                              c.name.c_str(), job.engine.c_str(), m.name.c_str(), m.value, m.error_estimate, *value, *a, *b, *q, p, estimate,
                              text(tolerance).c_str(), relative ? "rel" : "abs", measured, measured / tolerance);
            job.lines.push_back(line);
        }
    });
    for (const auto& job : jobs)
        for (const auto& l : job.lines) std::printf("%s\n", l.c_str());
    return 0;
}

}  // namespace
}  // namespace tramp

int main(int argc, char** argv) {
    try {
        return tramp::main_(argc, argv);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "derive_tolerances: %s\n", e.what());
        return 1;
    }
}
