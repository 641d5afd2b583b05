// The converged truth of a case and its predictable horizon (docs/metrics.md#converged-truth).
//
// For every dynamic metric of a case (apex_k, contact_duration_k, touch_k, max_energy_gain,
// passed_through, a free net's probe_w_k, probe_w_end, net_energy_end) the truth is what the model's physics gives as dt → 0, found by the most
// accurate scheme there is, rk4 with every kink stepped onto (truth/truth_run.hpp), on a ladder
// h, h/2, h/4, Richardson-extrapolated with its observed order and an error estimate (GCI). A
// fourth run at h/4 starts the ball 1e-9 m away on each axis. A metric is *predictable* when its
// extrapolation is sound and that nudge leaves it unchanged; every metric of a phase at or after
// the first phase with an unpredictable metric is beyond the case's horizon. Only predictable
// metrics may be judged: a check on any other is UNPREDICTABLE (validation/horizon.hpp).
//
// The truth depends on the physics alone (scene, ball, gravity, duration), not on the case's dt,
// integrator or engines: seed_drop, seed_drop_fine and seed_drop_substep share one. It is cached
// in OUT/converged/ under a hash of that physics and kTruthVersion.
#pragma once

#include "core/metric_families.hpp"
#include "runs/progress.hpp"
#include "runs/runner.hpp"
#include "tables/case_table.hpp"
#include "tables/truth_table.hpp"

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace tramp {

// The truth procedure's version, part of the cache key. Bump it when a change alters what a
// truth run computes or how it is judged: the model's force laws or scene set-up (model/, core/),
// the truth stepper (truth/truth_run.cpp), the ladder or the perturbation, the metric
// definitions (runs/metrics.cpp, core/contact_phases.hpp) or the predictability rules below.
// The git commit is deliberately not part of the key: a warm `tramp validate` reuses the cache
// across every commit that leaves the physics alone, and nothing else can change a truth.
inline constexpr int kTruthVersion = 4;  // 4: a free net's probe_w_k, probe_w_end, net_energy_end

// The ladder: h = the largest power of two at or below 2√2/ω_max over kLadderDivisor, ω_max the
// stiffest mode's Gershgorin frequency (ω_max·h ≤ 2.83/16 ≈ 0.18: some 35 steps per period of the
// stiffest mode), and at most half of rk4's damped-mode limit (model/integrators/stability.hpp), then
// h/2 and h/4. Powers of two keep every grid time k·h exact.
inline constexpr double kLadderDivisor = 16;
// The nudge: the ball's start moved by this much along x, y and z (|δ| = 1.7e-9 m). Far below
// anything a user could mean (a start is written to the millimetre at best, and the CSV reader's
// round-off alone is 1e-15 m), and far above the round-off of a start of metres, so the runs
// really differ: a metric it moves by much more than itself is chaotic, not uncertain.
inline constexpr double kNudge = 1e-9;  // m
// (a) sound: the changes over the ladder shrink at an order of at least kMinOrder (rk4 with its
// kinks located converges at order 4, measured 5.3–7.9 on the seed cases from a pre-asymptotic
// coarse rung; plain rk4 across the kinks shows 2, a chaotic metric does not shrink at all), and
// the error estimate is at most kMaxRelativeError of the value (the truth must be ten times
// finer than the tightest relative tolerance a check puts on an engine, 1%).
inline constexpr double kMinOrder = 3;
// Changes over the whole ladder below kResolution of the value count as converged whatever order
// they show: the located kinks leave an erratic floor of ~1e-8 relative (a node that grazes the
// ball within one coarse step; seed_offcentre contact_duration_1 changes by 5e-9 s, then -1e-9 s),
// where an order means nothing. The largest change is then the error estimate.
inline constexpr double kResolution = 1e-6;
inline constexpr double kMaxRelativeError = 1e-3;
// (b) unchanged: the nudge moves the metric by at most the ladder's error estimate or
// kNudgeRelative of its value, whichever is larger. A metric of metres or tenths of seconds moved
// by a 1e-9 m nudge by more than 1e-6 of itself has amplified the nudge some thousand times:
// past that, a start known to a millimetre would not fix it.
inline constexpr double kNudgeRelative = 1e-6;
// max_energy_gain is not extrapolated (it is a maximum over the run, already a fraction of
// |E(0)|): the finest run's value, its error the largest difference from it over the other runs,
// predictable when that is below this.
inline constexpr double kEnergyGainSpread = 1e-6;

struct TruthMetric {
    std::string name;
    double value = 0;
    double error_estimate = 0;  // absolute, of `value`
    std::optional<double> observed_order;  // extrapolated metrics only
    bool predictable = false;
    std::string reason;  // one line: why not, or how the value was found
    std::optional<double> phase_begin;  // start of its contact or flight phase (s), finest run
    std::array<std::optional<double>, 4> runs;  // the value at h, h/2, h/4 and nudged at h/4
};

struct CaseTruth {
    std::string case_name;
    std::string fingerprint;
    double h = 0;  // the ladder's coarsest step (s)
    double horizon = 0;  // start of the first phase with an unpredictable metric (s); the duration if none
    std::vector<TruthMetric> metrics;
    // Ball height of the finest run, every kHeightStep seconds from 0 (for tramp sweep).
    std::vector<double> z;
    double window_end = 0;  // start of the second contact phase in the finest run (s), else the duration
    double z_error = 0;  // RMS of z(h/4) − z(h/2) up to window_end (m)

    const TruthMetric* find(const std::string& metric) const;
    double z_at(double t) const;  // linear between the stored heights
};

inline constexpr double kHeightStep = 1e-4;  // s

// The physics that decides a truth, as text: every scene and ball parameter, gravity, duration,
// the ladder and kTruthVersion.
std::string truth_fingerprint(const CaseSpec& c);

// The truths of `cases`, one per distinct fingerprint computed on up to `threads` threads (the
// runs of all of them share the threads), each read from `cache_dir` when cached there and
// written there when computed. Results keep the order of `cases`.
// `progress`, when given, is told of every truth run ("<case> truth h/4") as it starts and ends.
std::vector<CaseTruth> case_truths(const std::vector<const CaseSpec*>& cases, const std::filesystem::path& cache_dir,
                                   int threads, Progress* progress = nullptr);

// The truth as engine `converged`, for metrics.csv and as the reference of checks.
EngineResult converged_result(const CaseTruth& truth);

// Every metric of every truth, with its case's horizon, as OUT/truth.csv holds them.
std::vector<TruthRow> truth_rows(const std::vector<CaseTruth>& truths);

}  // namespace tramp
