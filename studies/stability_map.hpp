// Stability map: the largest dt each integrator survives, found by bisection, set
// beside the estimate the model enforces — per case and integrator (how tight the estimate is on
// every case; below 1 it would be unsafe), and for the seed drop started just above the net
// against the contact stiffness (how the two scale).
#pragma once

#include "runs/progress.hpp"
#include "tables/case_table.hpp"
#include "tables/stability_map_table.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace tramp {

// A run is stable when it ends with finite states and its energy never exceeds E(0) by more than
// 10% of |E(0)|: a damped scene gains nothing, a blow-up gains without bound.
bool runs_stably(const CaseSpec& c, double dt);

// The largest stable dt of `c` on `integrator` over runs of `duration` s: bracketed from the
// estimate (doubling up to 64 × it, or to 20 steps a run, where it is `capped`; halving down when
// the estimate itself fails), then bisected in log dt to 1%.
StabilityRow measure_stability(const CaseSpec& c, const std::string& integrator, double duration);

// 60 s, the span the estimate is promised safe over, unless that is more than `node_steps` node-steps
// at the estimate's dt: then the case's own duration.
double stability_duration(const CaseSpec& c, double node_steps = 2e9);

// Every case × integrator, each over stability_duration, on up to `threads` threads; `progress`,
// when given, is told of each ("<case> <integrator> stability").
std::vector<StabilityRow> case_stability_map(const std::vector<const CaseSpec*>& cases,
                                             const std::vector<std::string>& integrators, int threads,
                                             Progress* progress = nullptr);

// The family against contact stiffness (its own duration).
std::vector<StabilityRow> stability_map(const CaseSpec& family, const std::vector<std::string>& integrators,
                                        const std::vector<double>& contact_stiffnesses, Progress* progress = nullptr);

}  // namespace tramp
