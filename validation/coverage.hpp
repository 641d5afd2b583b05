// OUT/coverage.csv from a validation's judged checks (docs/metrics.md#coverage-of-the-scene-features):
// per scene feature (validation/coverage_features.hpp) and covered engine, the validated cases that
// have it, the checks that judge the engine on them against a source of another lineage or a
// stated value (tables/engine_judge.hpp) and were judged — not SKIPPED, not UNPREDICTABLE —, and
// why there is none when there is none (or why the feature does not apply to the engine).
#pragma once

#include "tables/check_table.hpp"
#include "tables/coverage_table.hpp"

#include <string>
#include <vector>

namespace tramp {

// The reason of a feature no validated case has.
inline constexpr const char* kNoCaseReason = "no case has this feature";

// Per feature of scene_features(), in its order, one row per covered_engines(), in theirs, from
// the checks `outcomes` of `cases`: each case's rows united.
std::vector<CoverageRow> coverage_rows(const std::vector<const CaseSpec*>& cases,
                                       const std::vector<CheckResult>& outcomes);

// The coverage of two disjoint sets of cases, row by row (engine and feature) in the order of `a`
// (then the rows only `b` has): a feature that does not apply stays so; else the cases and the
// checks united; the reasons of the parts that have cases, only while no check judges the
// feature; kNoCaseReason while no part has a case.
std::vector<CoverageRow> united(const std::vector<CoverageRow>& a, const std::vector<CoverageRow>& b);

}  // namespace tramp
