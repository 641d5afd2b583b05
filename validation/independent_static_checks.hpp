// The checks `tramp validate` makes by rule for the static stages of engine `independent`
// (docs/metrics.md#the-independent-statics), not by rows of checks.csv: the twin of every check
// against `exact` on a static metric, and the check of `independent` against `exact` on every
// static metric both give.
#pragma once

#include "runs/runner.hpp"
#include "tables/case_table.hpp"
#include "tables/check_table.hpp"

#include <vector>

namespace tramp {

// Whether `independent` runs the stage of static metric `metric` on case `c`: the engine takes the
// case (its cost rule in node-seconds) and its static cost rule admits the stage.
bool independent_solves(const CaseSpec& c, const std::string& metric);

// The twin of each check against `exact` on a static metric (rest_sag, loaded_sag, ball_rest_z)
// whose stage `independent` solves: the same case, metric, candidate, tolerance and kind, against
// `independent`; line 0, as every check made by rule.
std::vector<CheckSpec> independent_static_twins(const std::vector<CheckSpec>& checks, const CaseLibrary& library);

// The round-off of a static metric of case `c` (m): 16 ε of the largest coordinate its positions
// reach (the plate centre's distance from the origin, its half width and the ball's radius), the
// bits two codes may differ by in a difference of positions whatever their residuals.
double static_roundoff(const CaseSpec& c);

// The check of `independent` (candidate) against `exact` (reference) on every static metric both
// produced: abs, its tolerance `independent`'s stated error e_i, exact's e_i/10 (its residual
// bound is a tenth of the one e_i is measured at, through the same stiffness) and static_roundoff.
std::vector<CheckSpec> static_agreement_checks(const std::vector<EngineResult>& results, const CaseLibrary& library);

}  // namespace tramp
