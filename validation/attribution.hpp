// Which physical parameter explains a suspect's discrepancy (docs/metrics.md#diagnosis): the
// sensitivity of each failing metric to each parameter the case gives a nonzero value, by a
// one-sided finite difference with the engine that stands for the suspect (its own, or its twin:
// core/engine_names.hpp), of the metrics steady in that engine at the case's dt, then the best
// single-parameter explanation by least squares, held to the checks that passed.
#pragma once

#include "runs/runner.hpp"
#include "tables/case_table.hpp"
#include "tables/check_table.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace tramp {

// The relative step of the finite differences: far above the metrics' round-off (relaxation
// settles to 1e-9 m/s, a dynamic run is deterministic) and small enough to stay linear.
inline constexpr double kProbeStep = 1e-3;

// An explanation that asks a parameter to change by more than half its value is no small defect
// and leaves the linear range the fit stands on: it is not offered.
inline constexpr double kLargestChange = 0.5;

// A change below a millionth of a parameter's value is below what the rows resolve: the model
// settles its statics within 1e-6 of exact (docs/metrics.md, drawn scenes), and a regression row
// at 1e-9 moves by more than that when only the relaxation's stopping point moves (seed_drop's
// loaded_sag by 1.6e-8 as its dashpots weaken 5%). It is not offered as a factor.
inline constexpr double kSmallestChange = 1e-6;

// One failed check as the least squares sees it: the suspect's value minus the other side's, over
// the check's tolerance in the metric's unit (a contact duration, counted in whole steps, at least
// the case's dt).
struct Discrepancy {
    std::string metric;
    double scaled = 0;  // (suspect − other) / scale
    double scale = 1;
    double suspect_value = 0;  // in the metric's unit
    double other_value = 0;
    std::string suspect;  // the suspect's side of the check
    std::string other;  // the source on the other side
};

// The rows of the failed checks of one case between `suspect` (sharing one code) and a source
// outside it; a count (touch_k, passed_through, steps, max_contacts, refused) has no derivative and
// is left out.
std::vector<Discrepancy> discrepancies(const std::vector<const CheckResult*>& checks,
                                       const std::vector<std::string>& suspect, double dt);
// The same rows of the checks that passed: what the defect did not move. An explanation must keep
// them within their tolerance: a change that moves a passing metric past it (a ball heavier by 0.1%
// moves the loaded sag 1e3 tolerances) explains nothing.
std::vector<Discrepancy> held_rows(const std::vector<const CheckResult*>& checks,
                                   const std::vector<std::string>& suspect, double dt);

// The rows of the statics (rest_sag, loaded_sag, ball_rest_z): smooth in every parameter, since an
// equilibrium does not depend on the steps that reach it.
std::vector<Discrepancy> static_rows(const std::vector<Discrepancy>& rows);
// The rows a first estimate from a small step can read: the statics when the case has any, else
// apex_k, else all. At a coarse dt apex_k is rough in the parameters (at dt 1e-3 the seed drop's
// apex_1 moves up and down by 0.5% as the stiffness grows by 0.2%: where in a step the contact's
// kinks fall), contact durations move by whole steps and by the merging of chatter, and
// max_energy_gain is a maximum over a chattering contact.
std::vector<Discrepancy> smooth_rows(const std::vector<Discrepancy>& rows);

// The nudge that tells a steady row from a chaotic one: a relative change of one parameter a
// millionth of kProbeStep. At dt 1e-3 the seed's off-centre drop is chaotic from its second bounce
// (a stiffness 1e-10 higher moves apex_3 by 12 mm, 500 of its tolerances), though the converged
// truth, at its finer dts, predicts it up to 5.9 s.
inline constexpr double kChaosNudge = 1e-9;

// The rows that answer the nudge as a smooth function would: a row is chaotic in the engine at the
// case's dt when the nudge moves it by more than 1e-3 of what the small step of the same parameter
// does (linear: 1e-6) and by more than 1e-3 of its tolerance (not round-off); no factor reproduces
// a chaotic row, and it is left out.
std::vector<Discrepancy> steady_rows(const std::vector<Discrepancy>& rows, const Metrics& base, const Metrics& nudged,
                                     const Metrics& stepped);

// The parameters to vary in a case: the physical ones (tables/physical_parameters.hpp) it gives a
// nonzero value.
std::vector<std::string> parameters_to_vary(const CaseSpec& c);

// One engine's run of a case as loaded from `folder` with `overrides` and, when given, `probe`
// (a relative change of one parameter in that engine alone), only the stages `stages`; none when
// the changed case is bad input or the run fails.
std::optional<Metrics> probe_run(const std::filesystem::path& folder, std::vector<Override> overrides,
                                 const std::string& case_name, const std::string& engine, const Stages& stages,
                                 const std::optional<Override>& probe = std::nullopt);
// The probe: `engine`'s value of `key` scaled by 1 + step. A scale leaves a zero where the
// table has one, so the probe of a parameter the case gives a value never moves a scene it does
// not use out of its domain (a damping of 0 made negative).
Override relative_change(const std::string& key, double step, const std::string& engine);

// The least-squares fit of the discrepancies to one parameter's effect: with s_i the change of row
// i per unit relative change of the parameter (scaled like the row), the change η = −Σ s·d / Σ s²
// that takes the suspect back to the other side, and the share 1 − |d + s·η|²/|d|² it explains.
struct Fit {
    double change = 0;  // η
    double explained = 0;  // `share`, or 0 when the change moves a held row past its tolerance
    double share = 0;  // 1 − |d + s·η|²/|d|² over the failed rows
    int breaks = 0;  // held rows the change moves past their tolerance (|d + s·η| > 1)
};
// How much of the discrepancy a run at a change itself takes back: 1 − |d + Δ|²/|d|², Δ the rows'
// change from `base` to `run` (scaled like them); 0 when it moves a held row past its tolerance.
// The fit along a chord extrapolates where the metrics are rough; this is what the run showed.
std::optional<Fit> reproduced(const std::vector<Discrepancy>& rows, const std::vector<Discrepancy>& held,
                              const Metrics& base, const Metrics& run, double change);
// Better explains more; between equals (two that break a held row), the larger share.
bool better(const Fit& a, const Fit& b);
// `base` and `changed`: the engine's metrics at the suspect's values and after relative change `step`.
// Its sums Σ s·d, Σ s², Σ d², which fits over several cases add.
struct FitSums {
    double sd = 0, ss = 0, dd = 0;
};
std::optional<FitSums> fit_sums(const std::vector<Discrepancy>& rows, const Metrics& base, const Metrics& changed,
                                double step);
std::optional<Fit> fit(const std::vector<Discrepancy>& rows, const Metrics& base, const Metrics& changed, double step);
// The fit of the failed rows, judged on the held ones too: a change that moves a check that passed
// past its tolerance explains nothing, whatever share of the failed rows it takes back.
std::optional<Fit> fit(const std::vector<Discrepancy>& rows, const std::vector<Discrepancy>& held, const Metrics& base,
                       const Metrics& changed, double step);

// The suspect's parameter over the table's: the engine ran a value v (the table's, or what a --set
// made of it) and v·(1 + η) brings it back to the consensus, whose value is the table's, so the
// suspect acts as if the table's value were multiplied by 1 / (1 + η).
inline double factor_of(double change) { return 1 / (1 + change); }

// A row the diagnosis can back with a factor is smooth in the parameters: along a chord the probes
// already ran (a run of one parameter at change η), it moves as the small step of that parameter
// predicts, Δ ≈ s·η. A jump (two contact phases merging: seed_drop's contact_duration_2 going
// 0.128 → 0.052 s as its dashpots weaken 5%) or a maximum over a chatter (a resting ball's
// max_energy_gain) moves by other amounts altogether, and no smooth change explains it.
//
// The most a smooth row's change along a chord may stray from the small step's line, as a share
// of the larger of the two: over a chord of a few percent a smooth law's slope changes by about as
// much (ball_rest_z ∝ 1/contact_stiffness strays by |η|, 2% over a 2% change), so a quarter leaves
// room ten times over, where a jump or a chatter strays by its whole size.
inline constexpr double kLinearSpread = 0.25;
// A chord tests a row only when it moves the row (or the small step's line predicts it to move)
// by at least this share of the row's discrepancy: a change that leaves a row where it is says
// nothing of its curvature.
inline constexpr double kChordReach = 0.1;
// Only a chord from 5 small steps to a tenth of the value tests a row: a shorter one compares two
// neighbouring runs, where a rough metric's wobble (big_drop's apex_1 at dt 2e-4: 40% off the line
// between changes of 1e-3 and 1.16e-3) says nothing of a jump, and over a longer one a smooth law's
// slope changes by more than kLinearSpread (1/k over 30%: 30%).
inline constexpr double kShortestTestingChord = 5 * kProbeStep;
inline constexpr double kLongestTestingChord = 0.1;

// A run of one parameter at a relative `change`, with the small step of the same parameter.
struct Chord {
    const Metrics* stepped = nullptr;  // at kProbeStep
    const Metrics* run = nullptr;  // at `change`
    double change = 0;
};
// Whether the chord tests the row and, when it does, whether the row moved along the small step's
// line: |Δ − s·η| ≤ kLinearSpread·max(|Δ|, |s·η|) + 1 in tolerances (a tolerance: what no check
// sees); none when it does not test it (too long, or moving it too little) or a run lacks the metric.
std::optional<bool> linear_along(const Discrepancy& row, const Metrics& base, const Chord& chord);
// The smooth rows: linear along every chord that tests them (a smooth function is smooth in every
// parameter; a rough one strays along most), or tested by none (nothing tells against them); the
// others go to `rough` when given.
std::vector<Discrepancy> smooth_along(const std::vector<Discrepancy>& rows, const Metrics& base,
                                      const std::vector<Chord>& chords, std::vector<Discrepancy>* rough);

// What the stages of these metrics are (runner.hpp): only those the failing metrics need run.
Stages stages_for(const std::vector<Discrepancy>& rows);

}  // namespace tramp
