// Stability map (issue 6): for one case family — the seed drop started just above the net — the
// largest dt each integrator survives, found by bisection, against the contact stiffness, set
// beside the Gershgorin estimate the model enforces.
#pragma once

#include "suite/case_table.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace tramp {

struct StabilityPoint {
    std::string case_name, integrator;
    double contact_stiffness = 0;   // N/m
    double dt_estimate = 0;         // s, what the model refuses above
    double dt_largest_stable = 0;   // s, by bisection to 1%
};

// A run is stable when it ends with finite states and its energy never exceeds E(0) by more than
// 10% of |E(0)|: a damped scene gains nothing, a blow-up gains without bound.
bool runs_stably(const CaseSpec& c, double dt);

std::vector<StabilityPoint> stability_map(const CaseSpec& family, const std::vector<std::string>& integrators,
                                          const std::vector<double>& contact_stiffnesses);

void write_stability_map(const std::filesystem::path& path, const std::vector<StabilityPoint>& points);

}  // namespace tramp
