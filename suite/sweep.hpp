// Speed against error (issue 5): every integrator over a dt ladder, each run's error against a
// converged reference, and the CPU time it cost. The model's reference is rk4 extrapolated from
// dt/16, dt/32, dt/64 (dt: the case's); Bullet, which has one scheme, is judged against its own
// extrapolation from dt/8, dt/16, dt/32.
#pragma once

#include "model/integrator.hpp"
#include "suite/case_table.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace tramp {

struct SweepOptions {
    std::vector<std::string> integrators = integrator_names();
    std::vector<double> dt_factors = {2, 1, 0.5, 0.25, 0.125, 0.0625};   // × the case's dt
    std::vector<double> bullet_dt_factors = {2, 1, 0.5, 0.25};
    int repeats = 3;            // CPU time is the minimum over at least this many repeats (runs under
                                // 1 s CPU), and over as many as fill min_repeat_seconds, up to 50
    double min_repeat_seconds = 0.25;
    bool with_bullet = true;
};

struct SweepPoint {
    std::string case_name, engine, integrator;
    double dt = 0, cpu_seconds = 0;
    std::string metric;        // apex_1, contact_duration_1, trajectory_rms
    double value = 0;          // for trajectory_rms: the RMS difference itself (m)
    double error = 0;          // relative to the reference
    double reference = 0, reference_error = 0;   // converged value and its error estimate
};

// Runs the sweep for one case. Converged references are cached in `cache_dir` (tramp sweep:
// output_path(OUT, {"converged"})), as cache_dir/<case>/<engine>.csv joined by output_path, and
// reused while the case's parameters are unchanged.
std::vector<SweepPoint> sweep_case(const CaseSpec& c, const std::filesystem::path& cache_dir, const SweepOptions& options);

void write_work_precision(const std::filesystem::path& path, const std::vector<SweepPoint>& points);

}  // namespace tramp
