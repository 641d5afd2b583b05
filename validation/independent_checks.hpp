// The checks `tramp validate` makes by rule for engine `independent` (docs/metrics.md#independent),
// not by rows of checks.csv: the twin of every check against `converged` or `modal_exact`, the
// check of `converged` against `independent` on every metric both predict, and that of
// `independent` against `modal_exact` on a free net's motion.
#pragma once

#include "core/metric_families.hpp"
#include "runs/runner.hpp"
#include "tables/case_table.hpp"
#include "tables/check_table.hpp"
#include "tables/truth_table.hpp"
#include "truth/truth.hpp"

#include <array>
#include <vector>

namespace tramp {

// The job of `engine` on case `case_name` among `results`, when it ran (not refused as unsupported).
const EngineResult* supported_job(const std::vector<EngineResult>& results, const std::string& case_name,
                                  const std::string& engine);

// Whether engine `independent` runs case `c` (its cost rule admits it).
bool independent_runs(const CaseSpec& c);

// The metric families `independent` observes (independent/observation.cpp, docs/engines.md): the
// ball's bounce, the run's energy, passage and contacts, and a free net's probe and end energy;
// not a static metric.
inline constexpr std::array<MetricFamilyId, 9> kIndependentFamilies = {
    MetricFamilyId::apex,           MetricFamilyId::contact_duration,
    MetricFamilyId::touch,          MetricFamilyId::max_energy_gain,
    MetricFamilyId::passed_through, MetricFamilyId::max_contacts,
    MetricFamilyId::probe_w,        MetricFamilyId::probe_w_end,
    MetricFamilyId::net_energy_end};

// The families `modal_exact` gives as the exact motion at a stated instant, which `independent`
// observes too. Not `max_energy_gain`: a maximum over each engine's own samples (modal_exact's the
// case's dt grid, independent's its steps), round-off on both sides of a conserved energy.
inline constexpr std::array<MetricFamilyId, 3> kExactMotionFamilies = {
    MetricFamilyId::probe_w, MetricFamilyId::probe_w_end, MetricFamilyId::net_energy_end};

// modal_exact's own error, round-off alone (it has no time step): on a length 2.2e-14 m, 1e-11 of
// the vibrating nets' 2.24e-3 m sag, the figure the modal code is held to against the model
// (cases/README.md: measured within 6.1e-15 m); on an energy 1e-14 of its value, 64 ulps of a sum
// over the 64 nodes (measured 8.6e-16 from `converged` on vibrating_rk4).
inline constexpr double kModalExactLengthRoundOff = 2.2e-14;  // m
inline constexpr double kModalExactEnergyRoundOff = 1e-14;  // of the value

// The twin of each check against `converged` or `modal_exact` on a metric of kIndependentFamilies
// whose case `independent` runs: the same case, metric, candidate, tolerance and kind, against
// `independent`; line 0, as every check made by rule.
std::vector<CheckSpec> independent_twins(const std::vector<CheckSpec>& checks, const CaseLibrary& library);

// `checks` with `made` placed after them: the checks.csv rows first, then the checks made by rule,
// a case's together in cases.csv order, each case's in the order made (the order `tramp merge`
// puts them in).
std::vector<CheckSpec> by_rule_in_case_order(const std::vector<CheckSpec>& checks, const std::vector<CheckSpec>& made,
                                             const CaseLibrary& library);

// The resolution of the truth's value of `metric`, as the truth's own rules state it
// (truth/truth.hpp): changes below kResolution of the value count as converged whatever order they
// show (the erratic floor its located kinks leave), and a maximum over the run is judged to
// kEnergyGainSpread; a count or a flag has none.
double truth_resolution(const CaseTruth& truth, const TruthMetric& metric);

// The check of `converged` against `independent` on every metric the truth predicts and
// `independent` measured with a finite error: abs, its tolerance the two error estimates and the
// truth's resolution added.
std::vector<CheckSpec> truth_agreement_checks(const std::vector<CaseTruth>& truths,
                                              const std::vector<EngineResult>& results);

// The check of `independent` (candidate) against `modal_exact` (reference) on every metric of
// kExactMotionFamilies both measured, `independent`'s error finite: abs, its tolerance that error
// and modal_exact's round-off (kModalExactLengthRoundOff, or kModalExactEnergyRoundOff of its value).
std::vector<CheckSpec> exact_motion_agreement_checks(const std::vector<EngineResult>& results);

// OUT/truth.csv's rows with `independent`'s value and stated error of each metric it measured.
std::vector<TruthRow> with_independent_values(std::vector<TruthRow> rows, const std::vector<EngineResult>& results);

}  // namespace tramp
