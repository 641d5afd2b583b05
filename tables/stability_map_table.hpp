// OUT/stability_map.csv (docs/cli.md): the largest dt each integrator survives on a case beside
// the estimate the model enforces. Written by the stability map (studies/stability_map.hpp) and
// read by `tramp report`, here alone.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace tramp {

struct StabilityRow {
    std::string case_name, integrator;
    double contact_stiffness = 0;  // N/m (0 without a ball)
    double dt = 0;  // s, the case's own dt; 0 in maps older than the column
    double duration = 0;  // s, of every trial run; 0 in maps older than the column
    double dt_estimate = 0;  // s, what the model refuses above (for a run of `duration`)
    double dt_largest_stable = 0;  // s, by bisection to 1%
    bool capped = false;  // still stable at the largest dt tried: dt_largest_stable is a lower bound
    // dt_largest_stable / dt_estimate: above 1 the estimate is safe, and by how much it is loose.
    bool operator==(const StabilityRow&) const = default;
    double ratio() const { return dt_estimate > 0 ? dt_largest_stable / dt_estimate : 0; }
};

// Columns case,integrator,contact_stiffness,dt,duration,dt_estimate,dt_largest_stable,ratio,capped;
// written atomically.
void write_stability_map(const std::filesystem::path& path, const std::vector<StabilityRow>& rows);
// Requires case, integrator, contact_stiffness, dt_estimate and dt_largest_stable; dt, duration
// and capped are read when present. Throws InputError naming file, line and column for a missing
// column, a bad number or a capped cell that is not 0 or 1.
std::vector<StabilityRow> read_stability_map(const std::filesystem::path& path);

}  // namespace tramp
