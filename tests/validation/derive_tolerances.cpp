// The measurements behind the tolerances of cases/checks.csv against `converged` (cases/README.md;
// the rule is truth/derived_tolerance.hpp). A tool, not a test: it prints, per case and engine,
// every predictable metric of the converged truth, the engine's value at the case's dt, its own
// ladder, its scheme's order p, the discretisation error estimated from them,
//
//     E = max(|f(dt) − f(dt/2)|, |f(dt/2) − f(dt/4)|) · 2^p / (2^p − 1)
//
// (at least dt for a contact duration), the tolerance derived from it, T = 3·E + E_truth
// (rounded up to two digits), and the actual distance |f(dt) − truth| as a fraction of T. A
// metric gets a row only where the estimate bounds something: the engine converging on it (its
// change from dt/2 to dt/4 at most twice the one from dt to dt/2) and E at most 10% of the value.
// contact_substep's ladder is velocity Verlet at its contact substep. With --csv it
// prints the checks.csv rows instead.
//
//     build/release/tests/validation/derive_tolerances [--csv] [--engine E]... [case]...
//
// Without cases: every case of cases/cases.csv with a ball that a check names; without --engine:
// each case's engines column (dynamic engines only).
#include "runs/parallel.hpp"
#include "tables/case_table.hpp"
#include "tables/output_paths.hpp"
#include "tests/validation/validation_run.hpp"
#include "truth/derived_tolerance.hpp"
#include "truth/truth.hpp"
#include "validation/checks.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>

namespace tramp {
namespace {

std::string text(double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.2g", v);
    return buffer;
}

// One job's derived tolerances: as rows of checks.csv (--csv) or as the figures behind each.
void print_tolerances(const std::string& c, const std::string& engine, const EngineTolerances& result, bool as_csv) {
    if (!result.refused.empty()) {
        std::printf("# %s %s: omitted: %s\n", c.c_str(), engine.c_str(), result.refused.c_str());
        return;
    }
    for (const DerivedTolerance& d : result.rows) {
        if (!d.tolerance) {
            std::printf("# %s %s %s: omitted, %s\n", c.c_str(), engine.c_str(), d.metric.c_str(), d.why.c_str());
            continue;
        }
        const bool holds = d.distance && *d.distance <= *d.tolerance;
        if (as_csv)
            std::printf("%s%s,%s,converged,%s,%s,%s\n", holds ? "" : "# fails: ", c.c_str(), d.metric.c_str(),
                        engine.c_str(), text(*d.tolerance).c_str(), kind_name(d.kind).data());
        else
            std::printf("%s %s %s: truth %.9g ± %.2g, dt %.9g, %s, tolerance %s %s, distance %.2g (%.2f of it)\n",
                        c.c_str(), engine.c_str(), d.metric.c_str(), d.truth, d.truth_error, *d.value,
                        d.figures.empty() ? "integer" : d.figures.c_str(), text(*d.tolerance).c_str(),
                        kind_name(d.kind).data(), *d.distance,
                        *d.tolerance > 0 ? *d.distance / *d.tolerance : (*d.distance == 0 ? 0.0 : 1e300));
    }
}

int main_(int argc, char** argv) {
    bool as_csv = false;
    std::vector<std::string> engines, names;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--csv"))
            as_csv = true;
        else if (!std::strcmp(argv[i], "--engine") && i + 1 < argc)
            engines.push_back(argv[++i]);
        else
            names.push_back(argv[i]);
    }
    const CaseLibrary library = load_cases(kValidationCases);
    const std::vector<CheckSpec> checks = load_checks(kValidationCases / "checks.csv", library);
    std::vector<const CaseSpec*> cases;
    for (const auto& c : library.cases) {
        const bool named = names.empty()
            ? std::any_of(checks.begin(), checks.end(), [&](const CheckSpec& k) { return k.case_name == c.name; })
            : std::find(names.begin(), names.end(), c.name) != names.end();
        if (named && c.scene.ball) cases.push_back(&c);
    }
    const std::vector<CaseTruth> truths = case_truths(cases, output_path(kValidationRun, {"converged"}), 2);

    struct Job {
        const CaseSpec* spec;
        const CaseTruth* truth;
        std::string engine;
        EngineTolerances result;
    };
    std::vector<Job> jobs;
    for (std::size_t i = 0; i < cases.size(); ++i)
        for (const auto& e : engines.empty() ? cases[i]->engines : engines)
            if (e != "exact") jobs.push_back({cases[i], &truths[i], e, {}});
    parallel_for(static_cast<int>(jobs.size()), 2, [&](int j) {
        Job& job = jobs[static_cast<std::size_t>(j)];
        job.result = derive_tolerances(*job.spec, job.engine, *job.truth);
    });
    for (const auto& job : jobs) print_tolerances(job.spec->name, job.engine, job.result, as_csv);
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
