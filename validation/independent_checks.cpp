#include "validation/independent_checks.hpp"

#include "runs/engine_factory.hpp"

#include <algorithm>
#include <cmath>

namespace tramp {

namespace {

const std::string kIndependent(engine_traits(EngineId::independent).name);
const std::string kModalExact(engine_traits(EngineId::modal_exact).name);
const std::string kConverged(lineage_of("converged")->source);

template <std::size_t N>
bool in_families(const std::array<MetricFamilyId, N>& families, const std::string& metric) {
    const auto name = parse_metric(metric);
    return name && std::find(families.begin(), families.end(), name->id()) != families.end();
}

const EngineResult* independent_job(const std::vector<EngineResult>& results, const std::string& case_name) {
    return supported_job(results, case_name, kIndependent);
}

// A truth `independent` twins: the converged truth, or a free net's exact motion.
bool twinned_reference(const CheckSpec& check) {
    const auto source = check.reference_source();
    return source == SourceId::converged || source == SourceId::modal_exact;
}

}  // namespace

const EngineResult* supported_job(const std::vector<EngineResult>& results, const std::string& case_name,
                                  const std::string& engine) {
    for (const EngineResult& r : results)
        if (r.case_name == case_name && r.engine == engine && r.unsupported.empty()) return &r;
    return nullptr;
}

bool independent_runs(const CaseSpec& c) {
    const CaseSpec as_run = c.as_run_by(kIndependent);
    return engine_refusal(kIndependent, as_run.scene, as_run.run.integrator, as_run.run.duration).empty();
}

std::vector<CheckSpec> independent_twins(const std::vector<CheckSpec>& checks, const CaseLibrary& library) {
    std::vector<CheckSpec> twins;
    for (const CheckSpec& check : checks) {
        if (!twinned_reference(check) || check.candidate == kIndependent) continue;
        if (!in_families(kIndependentFamilies, check.metric)) continue;
        if (!independent_runs(library.find(check.case_name))) continue;
        CheckSpec twin = check;
        twin.reference = kIndependent;
        twin.line = 0;  // made by rule: no line of checks.csv
        twins.push_back(twin);
    }
    return twins;
}

std::vector<CheckSpec> by_rule_in_case_order(const std::vector<CheckSpec>& checks, const std::vector<CheckSpec>& made,
                                             const CaseLibrary& library) {
    // The checks already made by rule (line 0, after the last row of checks.csv) are ordered again
    // with the new ones.
    std::vector<CheckSpec> all = checks;
    all.insert(all.end(), made.begin(), made.end());
    auto first_made = std::find_if(all.begin(), all.end(), [](const CheckSpec& c) { return c.line == 0; });
    auto place = [&](const CheckSpec& c) {
        for (std::size_t i = 0; i < library.cases.size(); ++i)
            if (library.cases[i].name == c.case_name) return i;
        return library.cases.size();
    };
    std::stable_sort(first_made, all.end(),
                     [&](const CheckSpec& a, const CheckSpec& b) { return place(a) < place(b); });
    return all;
}

double truth_resolution(const CaseTruth&, const TruthMetric& metric) {
    const auto name = parse_metric(metric.name);
    if (!name) return 0;
    switch (name->family->truth) {
        case TruthRule::ladder:
            return kResolution * std::abs(metric.value);
        case TruthRule::run_maximum:
            return kEnergyGainSpread;
        default:
            return 0;  // a count or a flag: equal, or not
    }
}

std::vector<CheckSpec> truth_agreement_checks(const std::vector<CaseTruth>& truths,
                                              const std::vector<EngineResult>& results) {
    std::vector<CheckSpec> checks;
    for (const CaseTruth& truth : truths) {
        const EngineResult* job = independent_job(results, truth.case_name);
        if (!job) continue;
        for (const TruthMetric& m : truth.metrics) {
            const auto error = find_metric(job->metric_errors, m.name);
            if (!m.predictable || !error || !std::isfinite(*error)) continue;
            CheckSpec check;
            check.case_name = truth.case_name;
            check.metric = m.name;
            check.reference = kConverged;
            check.candidate = kIndependent;
            check.tolerance = m.error_estimate + *error + truth_resolution(truth, m);
            check.kind = CheckKind::abs;
            checks.push_back(check);
        }
    }
    return checks;
}

std::vector<CheckSpec> exact_motion_agreement_checks(const std::vector<EngineResult>& results) {
    std::vector<CheckSpec> checks;
    for (const EngineResult& exact : results) {
        if (exact.engine != kModalExact || !exact.unsupported.empty()) continue;
        const EngineResult* job = independent_job(results, exact.case_name);
        if (!job) continue;
        for (const Metric& m : exact.metrics) {
            const auto error = find_metric(job->metric_errors, m.name);
            if (!in_families(kExactMotionFamilies, m.name) || !error || !std::isfinite(*error)) continue;
            const bool energy = parse_metric(m.name)->family->kind == MetricKind::energy;
            CheckSpec check;
            check.case_name = exact.case_name;
            check.metric = m.name;
            check.reference = kModalExact;
            check.candidate = kIndependent;
            check.tolerance =
                *error + (energy ? kModalExactEnergyRoundOff * std::abs(m.value) : kModalExactLengthRoundOff);
            check.kind = CheckKind::abs;
            checks.push_back(check);
        }
    }
    return checks;
}

std::vector<TruthRow> with_independent_values(std::vector<TruthRow> rows, const std::vector<EngineResult>& results) {
    for (TruthRow& row : rows) {
        const EngineResult* job = independent_job(results, row.case_name);
        if (!job) continue;
        row.independent = find_metric(job->metrics, row.metric);
        row.independent_error = find_metric(job->metric_errors, row.metric);
    }
    return rows;
}

}  // namespace tramp
