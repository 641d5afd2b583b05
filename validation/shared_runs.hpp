// Jobs whose run is decided by the physics alone run once per physics: engine `independent`
// integrates with its own error-controlled step, so its run of a case depends on the scene, the
// ball, gravity and the duration, not on the case's dt or integrator, and two cases that differ
// only there (seed_four and seed_four_adaptive, 5.9 s of CPU each) share one run, as they share
// one converged truth (its cache key, truth/truth.hpp truth_fingerprint).
#pragma once

#include "runs/runner.hpp"

#include <string>
#include <vector>

namespace tramp {

// For each job, the index of the earlier job whose run stands for it, or its own index: an
// `independent` job of the same stages whose case, as `independent` runs it, has the same truth
// fingerprint.
std::vector<std::size_t> standing_jobs(const std::vector<RunJob>& jobs);

// run_jobs (runs/runner.hpp) over the jobs that stand for themselves; each other job's result is
// a copy of the run that stands for it, under its own case name, with a note naming that case and
// cpu_seconds 0 (the CPU was spent once, on the case that ran).
std::vector<EngineResult> run_jobs_once_per_physics(const std::vector<RunJob>& jobs, int threads,
                                                    const RecordOptions& record, Progress* shown);

}  // namespace tramp
