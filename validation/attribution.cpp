#include "validation/attribution.hpp"

#include "core/engine_names.hpp"
#include "core/input_error.hpp"
#include "tables/csv.hpp"
#include "tables/physical_parameters.hpp"
#include "validation/checks.hpp"
#include "validation/consensus.hpp"

#include <algorithm>
#include <cmath>

namespace tramp {

namespace {

// A count or a flag has no derivative in the parameters (core/metric_families.hpp); nor has a name
// no family has.
bool is_count(const std::string& metric) {
    const auto m = parse_metric(metric);
    return !m || !m->family->has_derivative();
}

bool in(const std::vector<std::string>& names, const std::string& name) {
    return std::find(names.begin(), names.end(), name) != names.end();
}

// The rows of the checks of one status between the suspect and a source outside it.
std::vector<Discrepancy> rows_of_status(const std::vector<const CheckResult*>& checks,
                                        const std::vector<std::string>& suspect, double dt, CheckStatus status) {
    std::vector<Discrepancy> rows;
    for (const auto* c : checks) {
        if (c->status != status || is_count(c->spec.metric) || !c->reference_value || !c->candidate_value) continue;
        const bool candidate_suspect = in(suspect, c->spec.candidate);
        const bool reference_suspect = !c->spec.stated && in(suspect, c->spec.reference);
        if (candidate_suspect == reference_suspect) continue;  // both or neither: no side to move toward
        double scale = absolute_tolerance(*c).value_or(c->spec.tolerance);
        // A duration counted in whole steps is known to a step at best.
        if (is_family(c->spec.metric, MetricFamilyId::contact_duration)) scale = std::max(scale, dt);
        if (!(scale > 0)) continue;
        const double mine = candidate_suspect ? *c->candidate_value : *c->reference_value;
        const double other = candidate_suspect ? *c->reference_value : *c->candidate_value;
        rows.push_back({c->spec.metric, (mine - other) / scale, scale, mine, other,
                        candidate_suspect ? c->spec.candidate : c->spec.reference,
                        candidate_suspect ? c->spec.reference : c->spec.candidate});
    }
    return rows;
}

}  // namespace

std::vector<Discrepancy> discrepancies(const std::vector<const CheckResult*>& checks,
                                       const std::vector<std::string>& suspect, double dt) {
    return rows_of_status(checks, suspect, dt, CheckStatus::fail);
}

std::vector<Discrepancy> held_rows(const std::vector<const CheckResult*>& checks,
                                   const std::vector<std::string>& suspect, double dt) {
    return rows_of_status(checks, suspect, dt, CheckStatus::pass);
}

std::vector<Discrepancy> static_rows(const std::vector<Discrepancy>& rows) {
    std::vector<Discrepancy> statics;
    for (const auto& r : rows)
        if (const Stage stage = stage_of(r.metric); stage == Stage::rest || stage == Stage::loaded)
            statics.push_back(r);
    return statics;
}

std::vector<Discrepancy> smooth_rows(const std::vector<Discrepancy>& rows) {
    if (auto statics = static_rows(rows); !statics.empty()) return statics;
    std::vector<Discrepancy> apexes;
    for (const auto& r : rows)
        if (is_family(r.metric, MetricFamilyId::apex)) apexes.push_back(r);
    return apexes.empty() ? rows : apexes;
}

std::vector<Discrepancy> steady_rows(const std::vector<Discrepancy>& rows, const Metrics& base, const Metrics& nudged,
                                     const Metrics& stepped) {
    constexpr double kFar = 1e-3;  // a thousand times a linear response, a thousandth of a tolerance
    std::vector<Discrepancy> steady;
    for (const auto& r : rows) {
        const auto at = find_metric(base, r.metric), nudge = find_metric(nudged, r.metric),
                   step = find_metric(stepped, r.metric);
        if (!at || !nudge || !step) continue;
        const double moved = std::abs(*nudge - *at);
        if (moved <= kFar * std::abs(*step - *at) || moved <= kFar * r.scale) steady.push_back(r);
    }
    return steady;
}

std::vector<std::string> parameters_to_vary(const CaseSpec& c) {
    std::vector<std::string> keys;
    for (const auto& key : physical_parameters())
        if (parameter_magnitude(c, key) != 0) keys.push_back(key);
    return keys;
}

Override relative_change(const std::string& key, double step, const std::string& engine) {
    return Override{key, csv::format_number(1 + step), engine, OverrideOp::scale};
}

std::optional<Metrics> probe_run(const std::filesystem::path& folder, std::vector<Override> overrides,
                                 const std::string& case_name, const std::string& engine, const Stages& stages,
                                 const std::optional<Override>& probe) {
    if (probe) overrides.push_back(*probe);
    // One thread per probe: the model's sweep on two threads is bit-identical to one
    // (tests/model/row_sweep_test), and the probes already run -j N at once, where two threads each
    // would wait on each other, spinning, on shared cores (threaded_drop's run: 1.8 s against 0.06 s).
    overrides.push_back(Override{"threads", "1", engine, OverrideOp::set});
    try {
        const CaseLibrary library = load_cases(folder, overrides, {case_name});
        EngineResult result = run_engine(library.find(case_name), engine, {}, stages);
        if (!result.failures.empty() || !result.unsupported.empty()) return std::nullopt;
        return std::move(result.metrics);
    } catch (const InputError&) {
        return std::nullopt;  // the changed value is out of its domain: this parameter cannot be probed so far
    }
}

namespace {

// Row i's change per unit relative change of the parameter, scaled like the row; none when a
// run lacks one of the metrics.
std::optional<std::vector<double>> slopes(const std::vector<Discrepancy>& rows, const Metrics& base,
                                          const Metrics& changed, double step) {
    std::vector<double> s;
    for (const auto& r : rows) {
        const auto before = find_metric(base, r.metric), after = find_metric(changed, r.metric);
        if (!before || !after) return std::nullopt;
        s.push_back((*after - *before) / (step * r.scale));
    }
    return s;
}

}  // namespace

std::optional<FitSums> fit_sums(const std::vector<Discrepancy>& rows, const Metrics& base, const Metrics& changed,
                                double step) {
    const auto s = slopes(rows, base, changed, step);
    if (!s) return std::nullopt;
    FitSums sums;
    for (std::size_t i = 0; i < rows.size(); ++i) {
        sums.sd += (*s)[i] * rows[i].scaled;
        sums.ss += (*s)[i] * (*s)[i];
        sums.dd += rows[i].scaled * rows[i].scaled;
    }
    return sums;
}

std::optional<Fit> fit(const std::vector<Discrepancy>& rows, const Metrics& base, const Metrics& changed, double step) {
    const auto sums = fit_sums(rows, base, changed, step);
    if (!sums || !(sums->ss > 0) || !(sums->dd > 0) || !std::isfinite(sums->ss)) return std::nullopt;
    // The least-squares residual |d + s·η|² at η = −Σ s·d / Σ s² is Σ d² − (Σ s·d)² / Σ s².
    const double change = -sums->sd / sums->ss;
    const double share = sums->sd * sums->sd / (sums->ss * sums->dd);
    return Fit{change, share, share, 0};
}

namespace {

// The held rows a change along the chord base → changed (a relative change `step`) moves past
// their tolerance; a fit that moves any explains nothing.
void hold(Fit& f, const std::vector<Discrepancy>& held, const Metrics& base, const Metrics& changed, double step) {
    for (const auto& h : held) {
        const auto s = slopes({h}, base, changed, step);
        if (s && std::abs(h.scaled + s->front() * f.change) > 1) ++f.breaks;
    }
    if (f.breaks > 0) f.explained = 0;
}

}  // namespace

std::optional<Fit> fit(const std::vector<Discrepancy>& rows, const std::vector<Discrepancy>& held, const Metrics& base,
                       const Metrics& changed, double step) {
    auto f = fit(rows, base, changed, step);
    if (f) hold(*f, held, base, changed, step);
    return f;
}

std::optional<Fit> reproduced(const std::vector<Discrepancy>& rows, const std::vector<Discrepancy>& held,
                              const Metrics& base, const Metrics& run, double change) {
    const auto s = slopes(rows, base, run, change);
    if (!s) return std::nullopt;
    double left = 0, dd = 0;
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const double r = rows[i].scaled + (*s)[i] * change;
        left += r * r;
        dd += rows[i].scaled * rows[i].scaled;
    }
    if (!(dd > 0)) return std::nullopt;
    Fit f{change, 1 - left / dd, 1 - left / dd, 0};
    hold(f, held, base, run, change);
    return f;
}

bool better(const Fit& a, const Fit& b) {
    return a.explained != b.explained ? a.explained > b.explained : a.share > b.share;
}

std::optional<bool> linear_along(const Discrepancy& row, const Metrics& base, const Chord& chord) {
    const auto at = find_metric(base, row.metric), step = find_metric(*chord.stepped, row.metric),
               run = find_metric(*chord.run, row.metric);
    if (!at || !step || !run || std::abs(chord.change) < kShortestTestingChord ||
        std::abs(chord.change) > kLongestTestingChord)
        return std::nullopt;
    const double predicted = (*step - *at) / (kProbeStep * row.scale) * chord.change;
    const double moved = (*run - *at) / row.scale;
    const double larger = std::max(std::abs(predicted), std::abs(moved));
    if (larger < kChordReach * std::abs(row.scaled)) return std::nullopt;
    return std::abs(moved - predicted) <= kLinearSpread * larger + 1;
}

std::vector<Discrepancy> smooth_along(const std::vector<Discrepancy>& rows, const Metrics& base,
                                      const std::vector<Chord>& chords, std::vector<Discrepancy>* rough) {
    std::vector<Discrepancy> smooth;
    for (const auto& r : rows) {
        bool linear = true;
        for (const auto& c : chords)
            if (const auto l = linear_along(r, base, c)) linear = linear && *l;
        if (linear)
            smooth.push_back(r);
        else if (rough)
            rough->push_back(r);
    }
    return smooth;
}

Stages stages_for(const std::vector<Discrepancy>& rows) {
    std::vector<std::string> metrics;
    for (const auto& r : rows) metrics.push_back(r.metric);
    return stages_of_metrics(metrics);
}

}  // namespace tramp
