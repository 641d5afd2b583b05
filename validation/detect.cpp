#include "validation/detect.hpp"

#include "core/input_error.hpp"
#include "tables/check_tally.hpp"
#include "tables/csv.hpp"
#include "tables/output_paths.hpp"
#include "validation/validation.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace tramp {

namespace {

// The first validation check (not a baseline row) that does not pass, in checks.csv order.
std::string first_failing_check(const Verdict& verdict) {
    for (const auto& r : verdict.outcomes)
        if (!is_regression(r.spec) && fails_validation(r.status)) return r.spec.id();
    return "";
}

// What every probe is judged against: the unchanged run of every other engine and the truth.
// The probed engine's jobs run in two tiers, the cheap ones first: most probes are caught there,
// and the dear ones (a 201×201 net) run only when the cheap ones passed.
struct Probing {
    const DetectOptions& options;
    const ValidationRun& unchanged;
    std::vector<RunJob> cheap_jobs, dear_jobs;  // the probed engine's jobs
    std::vector<EngineResult> cheap_unchanged, dear_unchanged;  // their unchanged results
    std::vector<EngineResult> fixed;  // every other engine's results and the converged truth
};

Probing probing(const DetectOptions& options, const ValidationRun& unchanged) {
    Probing p{options, unchanged, {}, {}, {}, {}, {}};
    std::vector<std::pair<double, std::size_t>> by_cost;  // the unchanged run's CPU time (s), job
    for (std::size_t i = 0; i < unchanged.jobs.size(); ++i)
        if (unchanged.jobs[i].engine == options.engine)
            by_cost.push_back({find_metric(unchanged.results[i].metrics, "cpu_seconds").value_or(0), i});
    std::sort(by_cost.begin(), by_cost.end());
    double total = 0;
    for (const auto& [cost, i] : by_cost) total += cost;
    double cheap = 0;  // the cheap tier: jobs from the cheapest up to half the total cost
    for (const auto& [cost, i] : by_cost) {
        const bool is_cheap = (cheap += cost) <= total / 2 || cost == 0;
        (is_cheap ? p.cheap_jobs : p.dear_jobs).push_back(unchanged.jobs[i]);
        (is_cheap ? p.cheap_unchanged : p.dear_unchanged).push_back(unchanged.results[i]);
    }
    for (const auto& r : unchanged.judged())
        if (r.engine != options.engine) p.fixed.push_back(r);
    return p;
}

std::vector<EngineResult> run_changed(const std::vector<RunJob>& jobs, const CaseLibrary& changed, int threads) {
    std::vector<RunJob> changed_jobs = jobs;
    for (auto& job : changed_jobs) job.spec = &changed.find(job.spec->name);
    return run_jobs(changed_jobs, threads);
}

// The first validation check that fails with `parameter` changed by `change` in the probed
// engine's run alone; empty when all pass; none when the change takes a case outside the
// parameter's domain (a rest length below 0): that change cannot be a defect of the model.
std::optional<std::string> probe(const Probing& p, const std::string& parameter, double change) {
    std::vector<Override> overrides = p.unchanged.overrides;
    overrides.push_back({parameter, csv::format_number(change), p.options.engine, OverrideOp::relative_change});
    std::optional<CaseLibrary> loaded;
    try {
        loaded = load_cases(p.options.cases_dir, overrides);
    } catch (const InputError&) {
        return std::nullopt;
    }
    const auto& u = p.unchanged;
    auto first_failing = [&](const std::vector<EngineResult>& cheap, const std::vector<EngineResult>& dear) {
        std::vector<EngineResult> results = cheap;
        results.insert(results.end(), dear.begin(), dear.end());
        results.insert(results.end(), p.fixed.begin(), p.fixed.end());
        return first_failing_check(judge(u.slice, u.checks, results, u.baseline, u.truths));
    };
    const std::vector<EngineResult> cheap = run_changed(p.cheap_jobs, *loaded, p.options.jobs);
    if (std::string check = first_failing(cheap, p.dear_unchanged); !check.empty() || p.dear_jobs.empty()) return check;
    return first_failing(cheap, run_changed(p.dear_jobs, *loaded, p.options.jobs));
}

struct Caught {
    double change;  // relative, positive
    std::string check;
};

// The smallest change of one sign that fails a check, to a factor 2; none up to `largest`.
// Decades first: the largest change that fits the parameter's domain must fail (else none), then
// a binary search over the decades down to `smallest` for the last that fails, then geometric
// bisection between it and the decade below, which passed, until they are a factor 2 apart.
// It takes the checks to catch every change above the smallest one they catch, as a defect's
// effect grows with its size.
std::optional<Caught> smallest_caught(const Probing& p, const std::string& parameter, double sign,
                                      const ProbeReport& report) {
    auto failing = [&](double change) {
        const std::optional<std::string> check = probe(p, parameter, sign * change);
        if (report) report(parameter, sign * change, check);
        return check;
    };
    int top = static_cast<int>(std::lround(std::log10(p.options.largest)));
    const int bottom = static_cast<int>(std::lround(std::log10(p.options.smallest)));
    std::optional<std::string> check;
    for (; top >= bottom; --top)  // the largest change inside the domain
        if ((check = failing(std::pow(10.0, top)))) break;
    if (!check || check->empty()) return std::nullopt;
    Caught caught{std::pow(10.0, top), *check};
    int passing = bottom - 1;  // the largest decade known to pass; below `bottom` while none is
    while (top - passing > 1) {
        const int middle = passing + 1 == bottom ? bottom : (top + passing) / 2;
        check = failing(std::pow(10.0, middle));
        if (check && !check->empty()) {
            top = middle;
            caught = {std::pow(10.0, middle), *check};
        } else {
            passing = middle;
        }
    }
    if (passing < bottom) return caught;  // caught at the smallest change probed
    double passed = std::pow(10.0, passing);
    while (caught.change / passed > 2) {
        const double middle = std::sqrt(passed * caught.change);
        check = failing(middle);
        if (check && !check->empty())
            caught = {middle, *check};
        else
            passed = middle;
    }
    return caught;
}

DetectabilityRow detectability(const Probing& p, const std::string& parameter, const ProbeReport& report) {
    DetectabilityRow row{parameter, std::nullopt, ""};
    for (const double sign : {1.0, -1.0}) {
        const auto caught = smallest_caught(p, parameter, sign, report);
        if (caught && (!row.smallest_relative_change || caught->change < *row.smallest_relative_change)) {
            row.smallest_relative_change = caught->change;
            row.check = caught->check;
        }
    }
    return row;
}

}  // namespace

Detection run_detect(const DetectOptions& o, Progress* progress, const ProbeReport& report) {
    if (!(o.smallest > 0 && o.smallest <= o.largest))
        throw InputError("detect: the probed changes must satisfy 0 < smallest <= largest");
    ValidationOptions v;
    v.cases_dir = o.cases_dir;
    v.case_names = o.case_names;
    v.overrides = o.overrides;
    v.jobs = o.jobs;
    v.out = o.out;
    const ValidationRun unchanged = run_validation_jobs(v, o.cases_dir, progress);
    Detection detection;
    const auto& u = unchanged;
    const std::vector<EngineResult> judged = u.judged();
    const Verdict verdict = judge(u.slice, u.checks, judged, u.baseline, u.truths);
    detection.unchanged_failure = first_failing_check(verdict);
    write_validation_tables(o.out, o.command_line, o.cases_dir, unchanged, judged, verdict);  // for tramp report
    if (detection.unchanged_failure.empty()) {
        const Probing p = probing(o, unchanged);
        for (const auto& parameter : physical_parameters())
            detection.rows.push_back(detectability(p, parameter, report));
    }
    write_detectability(output_path(o.out, {"detectability.csv"}), detection.rows);
    return detection;
}

}  // namespace tramp
