// Runs cases on engines and collects what `tramp run` writes (docs/cli.md): metrics per case and
// engine, and the ball trajectory of every dynamic run. A job that fails — a blow-up, a relaxation
// that does not settle, an engine that throws or refuses its dt — is a result too: its stage's
// metrics are missing and a Failure says why, and every other stage and job still runs.
#pragma once

#include "core/input_error.hpp"
#include "core/observables.hpp"
#include "core/state.hpp"
#include "runs/metrics.hpp"
#include "runs/progress.hpp"
#include "runs/trajectory.hpp"
#include "tables/case_table.hpp"
#include "tables/failure_table.hpp"
#include "tables/metric_table.hpp"
#include "tables/replay_table.hpp"

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace tramp {

// Snapshots are for pictures: scenes of up to this many nodes in all (a 141×141 net).
inline constexpr int kSnapshotNodeLimit = 20000;

// Node positions at one moment, for pictures of the scene.
struct Snapshot {
    double time = 0;
    NodeArrays positions;
    Vec3 ball_position = Vec3::Zero();
};

// Why a stage of a job produced no metrics. Stages (core/metric_families.hpp): `start` (the engine
// could not be built or refused the case's dt: nothing ran), or the stage of the metrics it makes.
struct Failure {
    Stage stage;
    double time = 0;  // simulated time when it happened (s); 0 when nothing ran
    std::string message;  // one line
};

struct EngineResult {
    std::string case_name;
    std::string engine;
    Metrics metrics;
    long samples = 0;  // samples the dynamic run observed (0: none ran); its ball.csv is
        // written during the run when RecordOptions::out is set
    std::vector<Snapshot> snapshots;  // at 0, ¼, ½, ¾ and the end of a dynamic run
    std::vector<std::string> notes;  // metrics that are not defined for this case, and why
    std::vector<Failure> failures;  // stages that failed, in the order they ran
    // The model's stability estimate refused the case's dt (the job's only metric is then
    // `refused` = 1 and its failure is at stage `start`).
    bool refused = false;
    // Why the engine cannot represent the case at all (engine_refusal: MuJoCo's size limits),
    // decided before anything runs. Not a failure of what is judged: its checks are SKIPPED.
    std::string unsupported;
    // replay.csv's rows, for a dynamic run with a ball (runs/replay_frames.hpp).
    std::vector<ReplayRow> replay;
};

// Which stages a job runs (validate runs only what its checks need).
struct Stages {
    bool rest = true, loaded = true, dynamic = true;
    bool order = false;  // observed_order: the run at dt … dt/8 against the modal engines
};

// What a dynamic run writes besides its result, as it goes.
struct RecordOptions {
    int frame_stride = 0;  // every K-th step as VTK (0: none)
    std::filesystem::path out;  // OUT/<case>/<engine>/ball.csv and frames/; empty: neither
};

// The engines a case runs: its `engines` column, or `forced` when not empty.
// What the metrics need of an engine's state after a step (docs/metrics.md, contact phases): the
// ball, the contact count, the located instant of a contact change and, unless `energy_and_passage`
// is false (the sweep reads no metric of them), the energy and the behind-net test.
class Engine;
Sample sample_of(const Engine& engine, bool energy_and_passage = true);
// The same of a state stepped without an Engine (the truth's rk4 with located events), its
// contacts counted by the caller and the instant of a contact change, if it located one.
Sample sample_of(const Scene& scene, const State& state, const ContactCount& contacts, double contact_change_time,
                 bool energy_and_passage = true);

// The case's engines column, or the `--engine` list in the order given, each engine once.
std::vector<std::string> engines_for(const CaseSpec& c, const std::vector<std::string>& forced);

// Refuses, before anything runs, what would fail at start: an unstable dt for the model, a scene
// the engine cannot represent, and unless `allow_slow`, a run whose estimated CPU time passes
// kSlowRunSeconds (runs/time_estimate.hpp) (InputError with the case's name and the reason;
// `tramp run` treats it as bad input).
void preflight(const CaseSpec& c, const std::string& engine, bool allow_slow = false);

// One case on one engine: static metrics (rest_sag, loaded_sag, ball_rest_z) and, for dynamic
// engines, the run with its dynamic metrics, steps and cpu_seconds — those of `stages`. Never
// throws for what an engine does: failures are recorded in the result (see Failure).
EngineResult run_engine(const CaseSpec& c, const std::string& engine, const RecordOptions& record = {},
                        const Stages& stages = {});

struct RunJob {
    const CaseSpec* spec;
    std::string engine;
    Stages stages = {};
};

// Runs the jobs on up to `threads` threads; results keep the jobs' order. `progress` is called
// after each job with (done, total, job) under a lock; `shown`, when given, is told of every job
// ("<case> <engine>") as it starts and finishes.
std::vector<EngineResult> run_jobs(const std::vector<RunJob>& jobs, int threads,
                                   const std::function<void(int, int, const RunJob&)>& progress = {},
                                   const RecordOptions& record = {}, Progress* shown = nullptr);

// The failed stages of every result, in the results' order, as OUT/failures.csv holds them.
std::vector<FailureRow> failure_rows(const std::vector<EngineResult>& results);

// Creates `out` and proves it writable before any work is done; InputError naming it otherwise.
void prepare_output_folder(const std::filesystem::path& out);

// Every metric of every result, in the results' order, as OUT/metrics.csv holds them.
std::vector<MetricRow> metric_rows(const std::vector<EngineResult>& results);

// OUT/<case>/<engine>/snapshots.csv and replay.csv (ball.csv is written by the run itself), each written
// atomically; a job that failed before its run removes an older run's files.
void write_trajectories(const std::filesystem::path& out, const std::vector<EngineResult>& results);

}  // namespace tramp
