// OUT/work_precision.csv (docs/cli.md): one run of `tramp sweep`, its error against the converged
// truth and the CPU time it cost. Written by `tramp sweep` and read by `tramp report`, here alone.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace tramp {

struct WorkPrecisionRow {
    std::string case_name, engine, integrator;
    double dt = 0;  // s
    double cpu_seconds = 0;  // integration alone, the least over the repeats (runs/loop_cost.hpp)
    std::string metric;  // apex_1, contact_duration_1, trajectory_rms
    double value = 0;  // for trajectory_rms: the RMS difference itself (m)
    double error = 0;  // relative to the reference
    double reference = 0, reference_error = 0;  // converged value and its error estimate
    double observe_seconds = 0;  // observing the run for these metrics, the least over the repeats
    double tolerance = 0;  // an error-controlled integrator's (docs/integrators.md); 0 for a fixed step
    bool operator==(const WorkPrecisionRow&) const = default;
};

// Columns case,engine,integrator,dt,cpu_seconds,metric,error,value,reference,reference_error,
// observe_seconds,tolerance; written atomically.
void write_work_precision(const std::filesystem::path& path, const std::vector<WorkPrecisionRow>& rows);
// Requires the columns a chart draws (case, engine, integrator, dt, cpu_seconds, metric, error);
// the others are read when present, else 0. Throws InputError naming file, line and column for a
// missing column or a bad number.
std::vector<WorkPrecisionRow> read_work_precision(const std::filesystem::path& path);

}  // namespace tramp
