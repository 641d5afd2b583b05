// The tolerance of a check of an engine against the converged truth, derived from the engine's
// own discretisation error at its dt (cases/README.md). The engine's scheme runs at the
// case's dt, dt/2 and dt/4 (values f₁, f₂, f₄; contact_substep: velocity Verlet at its contact
// substep, /2, /4, since halving dt does not refine its contact), and with its order p
//
//     E = max(|f₁ − f₂|, |f₂ − f₄|) · 2^p / (2^p − 1)     (at least dt for a contact duration)
//     tolerance = 3·E + E_truth                            (rounded up to two digits)
//
// A metric gets a tolerance only where that bounds something: the engine converging on it (its
// change from dt/2 to dt/4 at most twice the one from dt to dt/2, or, for a duration, every
// change within two steps) and E at most 10% of the value. touch_k and passed_through are
// integers: tolerance 0. Used by tests/validation/derive_tolerances (the rows of cases/checks.csv)
// and by `tramp validate --random` (the rows of OUT/random/checks.csv).
#pragma once

#include "tables/case_table.hpp"
#include "tables/check_status.hpp"
#include "truth/truth.hpp"

#include <optional>
#include <string>
#include <vector>

namespace tramp {

inline constexpr double kToleranceMultiple = 3;
inline constexpr double kUnresolvedFraction = 0.1;

struct DerivedTolerance {
    std::string metric;
    std::optional<double> tolerance;  // none: no check, `why` says why
    CheckKind kind = CheckKind::abs;  // abs or rel
    double truth = 0, truth_error = 0;
    std::optional<double> value;  // the engine's at the case's dt
    std::optional<double> distance;  // |value − truth|, relative for kind rel
    // Where the engine itself converges: Richardson's extrapolation of its step/2 and step/4 runs
    // with its order p, f₄ + (f₄ − f₂)/(2^p − 1); none for an integer metric or a missing run.
    // Its distance to the truth (relative for kind rel) is the law difference, free of dt.
    std::optional<double> limit, limit_distance;
    std::string why;  // for an omitted metric: one line
    std::string figures;  // the ladder, order, E (for the tool's printout)
};

struct EngineTolerances {
    std::string engine;
    std::string refused;  // the engine cannot run the case (its reason); no rows then
    std::vector<DerivedTolerance> rows;  // one per predictable metric of the truth
};

// Runs `engine` on `c` at dt (the judged run) and its own ladder, and derives the tolerance of
// every predictable metric of `truth`.
EngineTolerances derive_tolerances(const CaseSpec& c, const std::string& engine, const CaseTruth& truth);

}  // namespace tramp
