// Runs cases on engines and collects what `tramp run` writes (docs/cli.md): metrics per case and
// engine, and the ball trajectory of every dynamic run.
#pragma once

#include "core/state.hpp"
#include "suite/case_table.hpp"
#include "suite/metrics.hpp"
#include "suite/trajectory.hpp"

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace tramp {

// Node positions at one moment, for pictures of the scene.
struct Snapshot {
    double time = 0;
    NodeArrays positions;
    Vec3 ball_position = Vec3::Zero();
};

struct EngineResult {
    std::string case_name;
    std::string engine;
    Metrics metrics;
    Trajectory trajectory;            // empty for `exact`
    std::vector<Snapshot> snapshots;  // at 0, ¼, ½, ¾ and the end of a dynamic run
    std::vector<std::string> notes;   // metrics that could not be computed, and why
};

// What a dynamic run writes besides its result.
struct RecordOptions {
    int frame_stride = 0;              // every K-th step as VTK (0: none)
    std::filesystem::path out;         // frames go to OUT/<case>/<engine>/frames/
};

// The engines a case runs: its `engines` column, or `forced` when not empty.
std::vector<std::string> engines_for(const CaseSpec& c, const std::vector<std::string>& forced);

// Refuses, before anything runs, what would fail at start: an unstable dt for the model.
void preflight(const CaseSpec& c, const std::string& engine);

// One case on one engine: static metrics (rest_sag, loaded_sag, ball_rest_z) and, for dynamic
// engines, the run with its dynamic metrics, steps and cpu_seconds.
// Throws SimulationError when a run blows up.
EngineResult run_engine(const CaseSpec& c, const std::string& engine, const RecordOptions& record = {});

struct RunJob {
    const CaseSpec* spec;
    std::string engine;
};

// Runs the jobs on up to `threads` threads; results keep the jobs' order. `progress` is called
// after each job with (done, total, job) under a lock. The first error is rethrown after all
// threads stop.
std::vector<EngineResult> run_jobs(const std::vector<RunJob>& jobs, int threads,
                                   const std::function<void(int, int, const RunJob&)>& progress = {},
                                   const RecordOptions& record = {});

// Creates `out` and proves it writable before any work is done; InputError naming it otherwise.
void prepare_output_folder(const std::filesystem::path& out);

// OUT/metrics.csv and OUT/<case>/<engine>/ball.csv (and snapshots.csv), each written atomically.
void write_metrics(const std::filesystem::path& out, const std::vector<EngineResult>& results);
void write_trajectories(const std::filesystem::path& out, const std::vector<EngineResult>& results);

}  // namespace tramp
