#include "validation/checks.hpp"

#include "tables/csv.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <set>
#include <sstream>

namespace tramp {

void bless(Baseline& baseline, const std::vector<EngineResult>& results) {
    for (const auto& r : results) {
        // The run defines the case's metrics anew: drop what it no longer produces.
        for (auto it = baseline.begin(); it != baseline.end();)
            it = (std::get<0>(it->first) == r.case_name && std::get<1>(it->first) == r.engine) ? baseline.erase(it)
                                                                                               : std::next(it);
        for (const auto& m : r.metrics)
            if (!is_machine_cost(m.name)) baseline[{r.case_name, r.engine, m.name}] = m.value;
    }
}

std::vector<std::string> engines_of(const CheckSpec& check) {
    std::vector<std::string> engines;
    if (!is_reference_word(check.reference) && !check.stated) engines.push_back(check.reference);
    if (std::find(engines.begin(), engines.end(), check.candidate) == engines.end()) engines.push_back(check.candidate);
    return engines;
}

std::vector<std::string> engines_needed(const std::vector<CheckSpec>& checks, const std::string& name) {
    std::vector<std::string> engines;
    for (const auto& c : checks)
        if (c.case_name == name)
            for (const auto& e : engines_of(c))
                if (std::find(engines.begin(), engines.end(), e) == engines.end()) engines.push_back(e);
    return engines;
}

Stages stages_of_metrics(const std::vector<std::string>& metrics) {
    Stages stages{false, false, false};
    for (const auto& metric : metrics) {
        const Stage stage = stage_of(metric);
        stages.rest = stages.rest || stage == Stage::rest;
        stages.loaded = stages.loaded || stage == Stage::loaded;
        stages.dynamic = stages.dynamic || stage == Stage::dynamic;
        stages.order = stages.order || stage == Stage::order;
    }
    return stages;
}

Stages stages_needed(const std::vector<CheckSpec>& checks, const std::string& name, const std::string& engine) {
    std::vector<std::string> metrics;
    for (const auto& c : checks) {
        if (c.case_name != name) continue;
        const auto engines = engines_of(c);
        if (std::find(engines.begin(), engines.end(), engine) != engines.end()) metrics.push_back(c.metric);
    }
    return stages_of_metrics(metrics);
}

bool refusal_expected(const std::vector<CheckSpec>& checks, const std::string& name, const std::string& engine) {
    return std::any_of(checks.begin(), checks.end(), [&](const CheckSpec& c) {
        return c.case_name == name && is_family(c.metric, MetricFamilyId::refused) && c.candidate == engine;
    });
}

namespace {

// Why `engine` has no value of `metric` for the case: the failure of the stage that makes it, the
// note that names it, or that the job did not produce it.
std::string why_missing(const CheckSpec& check, const std::string& engine, const std::vector<EngineResult>& results) {
    const Stage stage = stage_of(check.metric);
    for (const auto& r : results) {
        if (r.case_name != check.case_name || r.engine != engine) continue;
        for (const auto& f : r.failures)
            if (f.stage == Stage::start || f.stage == stage) {
                std::ostringstream why;
                why << engine << " "
                    << (f.stage == Stage::start ? "did not start" : std::string(stage_name(f.stage)) + " failed");
                if (f.time > 0) why << " at t = " << f.time << " s";
                why << ": " << f.message;
                return why.str();
            }
        for (const auto& note : r.notes) {
            const std::string names = note.substr(0, note.find(':'));
            if ((", " + names + ",").find(", " + check.metric + ",") != std::string::npos) return engine + ": " + note;
        }
        if (is_family(check.metric, MetricFamilyId::refused)) return engine + " accepted the case's dt (no refusal)";
        return engine + " did not produce " + check.metric;
    }
    return "no " + engine + " run of " + check.case_name;
}

const EngineResult* job_of(const std::vector<EngineResult>& results, const std::string& case_name,
                           const std::string& engine) {
    for (const auto& result : results)
        if (result.case_name == case_name && result.engine == engine) return &result;
    return nullptr;
}

// `exact` found no stable equilibrium (its stage failed) where the engine on the other side found
// one: the judge's failure is a verdict against the pair, so the check fails rather than waits.
bool exact_alone_failed(const CheckSpec& check, const CheckResult& r, const std::vector<EngineResult>& results) {
    const bool reference_is_exact = !check.stated && check.reference_source() == SourceId::exact;
    const bool exact_missing_alone = (reference_is_exact && !r.reference_value && r.candidate_value) ||
        (source_id(check.candidate) == SourceId::exact && !r.candidate_value && r.reference_value);
    if (!exact_missing_alone) return false;
    const EngineResult* exact = job_of(results, check.case_name, "exact");
    const Stage stage = stage_of(check.metric);
    return exact &&
        std::any_of(exact->failures.begin(), exact->failures.end(), [&](const Failure& f) { return f.stage == stage; });
}

}  // namespace

CheckResult evaluate_check(const CheckSpec& check, const std::vector<EngineResult>& results, const Baseline& baseline) {
    CheckResult r;
    r.spec = check;
    auto value_of = [&](const std::string& engine) -> std::optional<double> {
        const EngineResult* job = job_of(results, check.case_name, engine);
        return job ? find_metric(job->metrics, check.metric) : std::nullopt;
    };
    if (check.stated) {
        r.reference_value = check.stated;
    } else if (check.reference_source() == SourceId::baseline) {
        const auto it = baseline.find({check.case_name, check.candidate, check.metric});
        if (it != baseline.end())
            r.reference_value = it->second;
        else
            r.reason = "no baseline value for " + check.candidate + " (bless one with --update-baseline)";
    } else {
        r.reference_value = value_of(check.reference);
        if (!r.reference_value) r.reason = why_missing(check, check.reference, results);
    }
    r.candidate_value = value_of(check.candidate);
    if (!r.candidate_value) r.reason = why_missing(check, check.candidate, results);
    // An engine that cannot represent the case judges nothing and is judged by nothing.
    for (const std::string& engine : engines_of(check))
        if (const EngineResult* job = job_of(results, check.case_name, engine); job && !job->unsupported.empty()) {
            r.status = CheckStatus::skipped;
            r.reason = engine + " cannot run this case: " + job->unsupported;
            return r;
        }
    if (!r.reference_value || !r.candidate_value) {
        r.status = exact_alone_failed(check, r, results) ? CheckStatus::fail : CheckStatus::missing;
        return r;
    }
    const double signed_difference = *r.candidate_value - *r.reference_value;
    if (check.kind == CheckKind::max) {
        // NaN stays NaN (and fails); below the reference counts as 0.
        r.difference = signed_difference > 0 || std::isnan(signed_difference) ? signed_difference : 0.0;
    } else {
        r.difference = std::abs(signed_difference);
        // Relative to a reference of 0 only an equal candidate has a finite difference: 0, not 0/0.
        if (check.kind == CheckKind::rel && r.difference != 0) r.difference /= std::abs(*r.reference_value);
    }
    // NaN differences fail: the comparison is written so that only a number within tolerance passes.
    r.status = r.difference <= check.tolerance ? CheckStatus::pass : CheckStatus::fail;
    return r;
}

std::vector<RunJob> validation_jobs(const std::vector<const CaseSpec*>& cases, const std::vector<CheckSpec>& checks,
                                    bool all_stages) {
    std::vector<RunJob> jobs;
    for (const CaseSpec* c : cases)
        for (const auto& engine : engines_needed(checks, c->name))
            jobs.push_back({c, engine, all_stages ? Stages{} : stages_needed(checks, c->name, engine)});
    return jobs;
}

std::vector<FailureRow> unexpected_failures(const std::vector<EngineResult>& results,
                                            const std::vector<CheckSpec>& checks) {
    std::vector<FailureRow> rows;
    for (const auto& r : results) {
        const bool expected = r.refused && refusal_expected(checks, r.case_name, r.engine);
        for (const auto& f : r.failures)
            if (!(expected && f.stage == Stage::start))
                rows.push_back({r.case_name, r.engine, std::string(stage_name(f.stage)), f.time, f.message});
    }
    return rows;
}

}  // namespace tramp
