// Speed against error: every integrator over a dt ladder, each run's error against a
// converged reference, and the CPU time its integration cost (observation apart). The reference of every engine is the case's
// converged truth (truth/truth.hpp: rk4 with the contact kinks located, Richardson over a ladder
// set by the physics, the one `tramp validate` judges against): Bullet's penalty ball is the
// model's physics.
#pragma once

#include "core/integrator_names.hpp"
#include "tables/case_table.hpp"
#include "tables/work_precision_table.hpp"
#include "truth/truth.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace tramp {

// The engines come from core/engine_names.hpp's table: the model with `integrators` at
// `dt_factors`, and every other dynamic engine that is no study (`bullet`, `mujoco`) with the
// schemes its traits offer (its own step where it offers none) at `judge_dt_factors`.
struct SweepOptions {
    std::vector<std::string> integrators = integrator_names();
    std::vector<double> dt_factors = {2, 1, 0.5, 0.25, 0.125, 0.0625};  // × the case's dt
    // An error-controlled integrator's points, at the case's dt (its sampling interval).
    std::vector<double> tolerances = {1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8};
    std::vector<double> judge_dt_factors = {2, 1, 0.5, 0.25};
    int repeats = 3;  // CPU time is the minimum over at least this many repeats (runs under
        // 1 s CPU), and over as many as fill min_repeat_seconds, up to 50
    double min_repeat_seconds = 0.25;
    bool with_judges = true;  // the engines other than the model
    // A judge named here runs only on these cases, and only where cases.csv has it among the
    // case's engines; a judge not named runs on every case. MuJoCo: the engine comparison of the
    // report needs the seed drop, and MuJoCo at the finer cases' dt would add minutes.
    std::vector<std::pair<std::string, std::vector<std::string>>> judge_cases = {{"mujoco", {"seed_drop"}}};
};

// Runs the sweep for one case against its truth (case_truths).
std::vector<WorkPrecisionRow> sweep_case(const CaseSpec& c, const CaseTruth& truth, const SweepOptions& options);
// The same, the truth read from `cache_dir` (tramp sweep: output_path(OUT, {"converged"})), or
// computed and cached there.
std::vector<WorkPrecisionRow> sweep_case(const CaseSpec& c, const std::filesystem::path& cache_dir,
                                         const SweepOptions& options);

}  // namespace tramp
