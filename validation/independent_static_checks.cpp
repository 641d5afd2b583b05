#include "validation/independent_static_checks.hpp"

#include "core/metric_families.hpp"
#include "runs/engine_factory.hpp"
#include "validation/independent_checks.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tramp {

namespace {

const std::string kIndependent(engine_traits(EngineId::independent).name);
const std::string kExact(engine_traits(EngineId::exact).name);

bool is_static(const std::string& metric) {
    const auto name = parse_metric(metric);
    return name && (name->family->stage == Stage::rest || name->family->stage == Stage::loaded);
}

// Exact's residual bound (1e-11 of the force scale) is a tenth of the residual of the state whose
// change e_i is (independent/static_run.hpp kErrorResidual, 1e-10 of the same scale).
constexpr double kExactShareOfTheError = 0.1;

}  // namespace

bool independent_solves(const CaseSpec& c, const std::string& metric) {
    const CaseSpec as_run = c.as_run_by(kIndependent);
    if (!engine_refusal(kIndependent, as_run.scene, as_run.run.integrator, as_run.run.duration).empty()) return false;
    return registration(kIndependent).static_refusal(as_run.scene, stage_of(metric)).empty();
}

std::vector<CheckSpec> independent_static_twins(const std::vector<CheckSpec>& checks, const CaseLibrary& library) {
    std::vector<CheckSpec> twins;
    for (const CheckSpec& check : checks) {
        if (check.reference_source() != SourceId::exact || check.candidate == kIndependent) continue;
        if (!is_static(check.metric) || !independent_solves(library.find(check.case_name), check.metric)) continue;
        CheckSpec twin = check;
        twin.reference = kIndependent;
        twin.line = 0;  // made by rule: no line of checks.csv
        twins.push_back(twin);
    }
    return twins;
}

double static_roundoff(const CaseSpec& c) {
    const TrampolineSpec& net = c.scene.trampolines.front();
    const double reach = net.translation.norm() + net.half_width() + (c.scene.ball ? c.scene.ball->radius : 0.0);
    return 16 * std::numeric_limits<double>::epsilon() * reach;
}

std::vector<CheckSpec> static_agreement_checks(const std::vector<EngineResult>& results, const CaseLibrary& library) {
    std::vector<CheckSpec> checks;
    for (const EngineResult& job : results) {
        if (job.engine != kIndependent || !job.unsupported.empty()) continue;
        const EngineResult* exact = supported_job(results, job.case_name, kExact);
        if (!exact) continue;
        for (const Metric& m : job.metrics) {
            const auto error = find_metric(job.metric_errors, m.name);
            if (!is_static(m.name) || !error || !find_metric(exact->metrics, m.name)) continue;
            CheckSpec check;
            check.case_name = job.case_name;
            check.metric = m.name;
            check.reference = kExact;
            check.candidate = kIndependent;
            check.tolerance = (1 + kExactShareOfTheError) * *error + static_roundoff(library.find(job.case_name));
            check.kind = CheckKind::abs;
            checks.push_back(check);
        }
    }
    return checks;
}

}  // namespace tramp
