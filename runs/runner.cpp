#include "runs/runner.hpp"

#include "core/engine_errors.hpp"
#include "core/input_error.hpp"
#include "core/metric_families.hpp"
#include "runs/ball_csv.hpp"
#include "runs/cpu_time.hpp"
#include "runs/engine_factory.hpp"
#include "runs/loop_cost.hpp"
#include "runs/order_of_accuracy.hpp"
#include "runs/parallel.hpp"
#include "runs/relaxation_ladder.hpp"
#include "runs/replay_frames.hpp"
#include "runs/stage_heartbeat.hpp"
#include "runs/static_problem.hpp"
#include "runs/step_loop.hpp"
#include "runs/time_estimate.hpp"
#include "runs/vtk_frames.hpp"
#include "tables/csv.hpp"
#include "tables/output_paths.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <mutex>
#include <sstream>

namespace tramp {

// The passage test counts only a ball that touches no node, so it is not made while one does
// (docs/metrics.md, passed_through).
Sample sample_of(const Scene& scene, const State& s, const ContactCount& contacts, double contact_change_time,
                 bool energy_and_passage) {
    Sample sample{s.time, s.ball_position, s.ball_velocity, contacts.nodes, contacts.first_trampoline};
    sample.contact_change_time = contact_change_time;
    sample.probe_w = probe_displacement(scene, s);
    if (!energy_and_passage) return sample;
    sample.energy = energy(scene, s, contacts.nodes).total();
    sample.behind_net = contacts.nodes == 0 && ball_behind_net(scene, s);
    return sample;
}

Sample sample_of(const Engine& engine, bool energy_and_passage) {
    return sample_of(engine.scene(), engine.state(), engine.contacts(), engine.contact_change_time(),
                     energy_and_passage);
}

namespace {

// A stage that threw while it ran: a blow-up names its time.
void record_exception(Stage stage, const std::exception& e, double time, EngineResult& result) {
    const auto* blow_up = dynamic_cast<const SimulationError*>(&e);
    result.failures.push_back({stage, blow_up ? blow_up->time() : time, e.what()});
}

// The engine for one stage; a failure at `start` (stated once for the job) when it cannot be built.
std::unique_ptr<Engine> build_engine(const std::string& engine_name, const Scene& scene, const RunSettings& run,
                                     const char* what, EngineResult& result) {
    try {
        return make_engine(engine_name, scene, run);
    } catch (const StabilityRefusal& e) {
        result.notes.push_back(std::string(what) + ": not computed: " + e.what());
    } catch (const std::exception& e) {
        result.failures.push_back({Stage::start, 0.0, e.what()});
    }
    return nullptr;
}

bool failed_to_start(const EngineResult& result) {
    return !result.failures.empty() && result.failures.front().stage == Stage::start;
}

// Why a relaxation that neither converged nor diverged gave up: its step budget, or a stall at every
// dt it tried.
std::string unsettled_message(const LadderRelaxation& ladder, long budget, const Scene& problem, double time) {
    std::ostringstream message;
    if (ladder.budget_spent)
        message << "relaxation ran out of its budget of " << budget << " steps (at most 2e6, and 5e8 node-steps over "
                << problem.total_nodes()
                << " nodes or twice the settling time, if more) before settling below 1e-9 m/s";
    else
        message << "relaxation did not settle below 1e-9 m/s: its kinetic-energy peaks stopped falling at every dt "
                << "down to " << ladder.dt << " s";
    message << " (t = " << time << " s, last speed " << ladder.result.max_speed << " m/s)";
    return message.str();
}

void static_metrics_by_relaxation(const CaseSpec& c, const std::string& engine_name, const Stages& stages,
                                  EngineResult& result) {
    auto relaxed = [&](const Scene& problem, Stage stage, const char* what) -> std::optional<StaticMeasures> {
        if (failed_to_start(result)) return std::nullopt;
        // The case's own engine first: a dt the estimate refuses is a note, as for the dynamic run.
        std::unique_ptr<Engine> engine = build_engine(engine_name, problem, c.run, what, result);
        if (!engine) return std::nullopt;
        auto build = [&](double dt) {
            if (dt == c.run.dt) return std::move(engine);
            RunSettings run = c.run;
            run.dt = dt;
            return make_engine(engine_name, problem, run);
        };
        const long budget = relaxation_budget(problem, c.run.dt);
        StageHeartbeat heartbeat(c.name + " " + engine_name + " " + std::string(stage_name(stage)) + " relaxation",
                                 budget);
        try {
            const LadderRelaxation ladder = relax_halving_dt(build, c.run.dt, budget, engine, &heartbeat);
            const RelaxationResult& r = ladder.result;
            const double time = engine->state().time;
            if (r.diverged) {
                std::ostringstream message;
                message << "at t = " << time
                        << " s the relaxation blew up (a speed went non-finite or the energy ran away after " << r.steps
                        << " steps)";
                result.failures.push_back({stage, time, message.str()});
                return std::nullopt;
            }
            if (r.ball_left_the_net) {
                result.notes.push_back(std::string(what) +
                                       ": no resting state, the ball left the net during relaxation");
                return std::nullopt;
            }
            if (!r.converged) {
                result.failures.push_back({stage, time, unsettled_message(ladder, budget, problem, time)});
                return std::nullopt;
            }
            return measure_static(problem, engine->state());
        } catch (const std::exception& e) {
            record_exception(stage, e, engine ? engine->state().time : 0.0, result);
            return std::nullopt;
        }
    };
    if (stages.rest)
        if (auto rest = relaxed(rest_problem(c.scene), Stage::rest, "rest_sag"))
            result.metrics.push_back({metric_name(MetricFamilyId::rest_sag), rest->sag});
    if (!stages.loaded) return;
    std::string why;
    if (const auto loaded = loaded_problem(c.scene, &why)) {
        if (auto m = relaxed(*loaded, Stage::loaded, "loaded_sag, ball_rest_z")) {
            result.metrics.push_back({metric_name(MetricFamilyId::loaded_sag), m->sag});
            result.metrics.push_back({metric_name(MetricFamilyId::ball_rest_z), m->ball_height});
        }
    } else if (c.scene.ball) {
        result.notes.push_back("loaded_sag, ball_rest_z: not defined: " + why);
    }
}

// A solve that finds no stable equilibrium fails its stage (docs/metrics.md): a check of exact
// against an engine that has the value then fails with exact's reason.
void static_metrics_solved(const CaseSpec& c, const EngineRegistration& engine, const Stages& stages,
                           EngineResult& result) {
    auto solved = [&](const Scene& problem, Stage stage) -> std::optional<StaticMeasures> {
        const StaticSolution r = engine.solve_static(problem);
        if (!r.converged) {
            result.failures.push_back({stage, 0.0, "no stable equilibrium found: " + r.failure});
            return std::nullopt;
        }
        return measure_static(problem, r.state);
    };
    if (stages.rest)
        if (auto rest = solved(rest_problem(c.scene), Stage::rest))
            result.metrics.push_back({metric_name(MetricFamilyId::rest_sag), rest->sag});
    if (!stages.loaded) return;
    std::string why;
    if (const auto loaded = loaded_problem(c.scene, &why)) {
        if (auto m = solved(*loaded, Stage::loaded)) {
            result.metrics.push_back({metric_name(MetricFamilyId::loaded_sag), m->sag});
            result.metrics.push_back({metric_name(MetricFamilyId::ball_rest_z), m->ball_height});
        }
    } else if (c.scene.ball) {
        result.notes.push_back("loaded_sag, ball_rest_z: not defined: " + why);
    }
}

// What a whole dynamic run measured: its metrics, and (with a ball) passage and contact extent,
// then its steps and costs.
void push_run_metrics(const CaseSpec& c, MetricsAccumulator& metrics, long steps, const LoopCost& cost,
                      const std::optional<IntegratorWork>& work, EngineResult& result) {
    for (const Metric& m : metrics.finish()) result.metrics.push_back(m);
    if (c.scene.ball) {
        result.metrics.push_back(metrics.passage());
        result.metrics.push_back(metrics.contact_extent());
    }
    result.metrics.push_back({metric_name(MetricFamilyId::steps), static_cast<double>(steps)});
    if (work) {
        result.metrics.push_back({metric_name(MetricFamilyId::steps_taken), static_cast<double>(work->steps)});
        result.metrics.push_back(
            {metric_name(MetricFamilyId::force_evaluations), static_cast<double>(work->force_evaluations)});
    }
    result.metrics.push_back({metric_name(MetricFamilyId::cpu_seconds), cost.seconds(LoopPart::integration)});
    result.metrics.push_back({metric_name(MetricFamilyId::observe_seconds), cost.seconds(LoopPart::observation)});
}

void dynamic_run(const CaseSpec& c, const std::string& engine_name, const RecordOptions& record, EngineResult& result) {
    if (failed_to_start(result)) return;
    auto engine = build_engine(engine_name, c.scene, c.run, "dynamic metrics", result);
    if (!engine) return;
    const long steps = std::lround(c.run.duration / c.run.dt);
    std::optional<FrameWriter> frames;
    if (record.frame_stride > 0) frames.emplace(output_path(record.out, {c.name, engine_name, "frames"}), c.scene);
    const bool snapshots = c.scene.total_nodes() <= kSnapshotNodeLimit;
    // cpu_seconds is the integration alone, observe_seconds the observables and the metrics made
    // of them as the run goes; ball.csv rows and the pictures are neither (runs/loop_cost.hpp).
    LoopCost cost;
    auto record_state = [&](long k) {
        const bool frame = frames && k % record.frame_stride == 0;
        const bool snapshot = snapshots && is_picture_moment(k, steps, 4);
        const bool replay = !record.out.empty() && c.scene.ball && is_picture_moment(k, steps, kReplayFrames);
        if (!frame && !snapshot && !replay) return;
        cost.pause();
        if (frame) frames->write(engine->state());
        if (snapshot)
            result.snapshots.push_back({engine->state().time, engine->state().position, engine->state().ball_position});
        if (replay) append_replay_frame(c.scene, engine->state(), result.replay);
        cost.resume();
    };
    // Memory does not grow with the duration: the metrics are accumulated and ball.csv is written
    // as the samples come.
    MetricsAccumulator metrics(kMinFlight, c.run.duration);
    std::optional<BallCsvWriter> ball_csv;
    if (!record.out.empty())
        ball_csv.emplace(output_path(record.out, {c.name, engine_name, "ball.csv"}), ball_csv_stride(c.run.dt));
    auto take = [&](const Sample& s) {
        metrics.add(s);
        cost.end_part(LoopPart::observation);
        if (ball_csv) ball_csv->add(s);
        ++result.samples;
        cost.end_part(LoopPart::recording);
    };
    StageHeartbeat heartbeat(c.name + " " + engine_name + " dynamic", steps);
    cost.start();
    try {
        step_and_observe(
            *engine, steps,
            [&](long k) {
                heartbeat.step(k);
                take(sample_of(*engine));
                record_state(k);
                return true;
            },
            &cost);
    } catch (const std::exception& e) {
        // ball.csv up to the last finite sample stays, to be looked at; no metric is made of the run.
        if (frames) frames->finish();
        if (ball_csv) ball_csv->commit();
        record_exception(Stage::dynamic, e, engine->state().time, result);
        return;
    }
    cost.stop();
    if (frames) frames->finish();
    if (ball_csv) ball_csv->commit();
    push_run_metrics(c, metrics, steps, cost, engine->work(), result);
}

// An engine that observes its own run (EngineRegistration::observe_dynamic): its metrics and the
// errors it states are taken as they are; no State of it reaches runs/metrics, so it takes no
// sample (`samples` stays 0) and writes no ball.csv.
void own_dynamic_run(const CaseSpec& c, const EngineRegistration& engine, EngineResult& result) {
    try {
        const OwnObservation own = engine.observe_dynamic(c.scene, c.run);
        for (const OwnMeasure& m : own.measures) {
            result.metrics.push_back({m.name, m.value});
            result.metric_errors.push_back({m.name, m.error});
        }
        result.metrics.push_back({metric_name(MetricFamilyId::steps), static_cast<double>(own.steps)});
    } catch (const std::exception& e) {
        record_exception(Stage::dynamic, e, 0.0, result);
    }
}

// A static stage the engine solves and observes itself (EngineRegistration::observe_static): its
// metrics and errors as they are, no state of it measured by runs/static_problem.
void own_static_stage(const CaseSpec& c, const EngineRegistration& engine, Stage stage, const char* what,
                      EngineResult& result) {
    if (!engine.observe_static) {
        if (stage == Stage::rest || c.scene.ball)
            result.notes.push_back(std::string(what) + ": not computed: engine " + result.engine +
                                   " runs the dynamic stage alone");
        return;
    }
    try {
        const OwnStaticStage own = engine.observe_static(c.scene, stage);
        if (!own.failure.empty()) result.failures.push_back({stage, 0.0, own.failure});
        if (!own.note.empty() && (stage == Stage::rest || c.scene.ball))
            result.notes.push_back(std::string(what) + ": " + own.note);
        for (const OwnMeasure& m : own.measures) {
            result.metrics.push_back({m.name, m.value});
            result.metric_errors.push_back({m.name, m.error});
        }
    } catch (const std::exception& e) {
        record_exception(stage, e, 0.0, result);
    }
}

// cpu_seconds is its whole job: the static stages and the dynamic one.
void run_own_observer(const CaseSpec& c, const EngineRegistration& engine, const Stages& stages, EngineResult& result) {
    const double cpu_start = thread_cpu_seconds();
    if (stages.rest) own_static_stage(c, engine, Stage::rest, "rest_sag", result);
    if (stages.loaded) own_static_stage(c, engine, Stage::loaded, "loaded_sag, ball_rest_z", result);
    if (stages.dynamic) own_dynamic_run(c, engine, result);
    result.metrics.push_back({metric_name(MetricFamilyId::cpu_seconds), thread_cpu_seconds() - cpu_start});
}

// observed_order, or a note saying why there is none.
void order_metric(const CaseSpec& c, const std::string& engine_name, EngineResult& result) {
    if (failed_to_start(result)) return;
    try {
        const ObservedOrder o = observed_order(c, engine_name);
        if (o.order)
            result.metrics.push_back({metric_name(MetricFamilyId::observed_order), *o.order});
        else
            result.notes.push_back("observed_order: not computed: " + o.why);
    } catch (const std::exception& e) {
        result.notes.push_back(std::string("observed_order: not computed: ") + e.what());
    }
}

}  // namespace

std::vector<std::string> engines_for(const CaseSpec& c, const std::vector<std::string>& forced) {
    if (forced.empty()) return c.engines;
    // `--engine model --engine model` would run the pair twice and write its rows twice.
    std::vector<std::string> once;
    for (const auto& e : forced)
        if (std::find(once.begin(), once.end(), e) == once.end()) once.push_back(e);
    return once;
}

void preflight(const CaseSpec& as_written, const std::string& engine, bool allow_slow) {
    const CaseSpec c = as_written.as_run_by(engine);
    if (const std::string why = engine_refusal(engine, c.scene, c.run.integrator, c.run.duration); !why.empty())
        throw InputError("case '" + c.name + "': engine " + engine + " refuses it: " + why);
    if (const std::string why = allow_slow ? std::string() : time_refusal(engine, c.scene, c.run); !why.empty())
        throw InputError("case '" + c.name + "': " + why);
    const EngineTraits* traits = find_engine(engine);
    if (!traits || !traits->refuses_unstable_dt) return;
    try {
        registration(engine).require_stable_dt(c.scene, c.run);
    } catch (const std::invalid_argument& e) {
        throw InputError("case '" + c.name + "': " + e.what());
    }
}

EngineResult run_engine(const CaseSpec& as_written, const std::string& engine, const RecordOptions& record,
                        const Stages& stages) {
    const CaseSpec c = as_written.as_run_by(engine);  // a scoped --set acts on this engine alone
    EngineResult result{
        c.name, engine, {}, {}, {}, {}, {}, false, engine_refusal(engine, c.scene, c.run.integrator, c.run.duration),
        {},     {}};
    if (!result.unsupported.empty()) return result;
    const EngineTraits* traits = find_engine(engine);
    if (traits && registration(engine).observe_dynamic) {
        run_own_observer(c, registration(engine), stages, result);
        return result;
    }
    if (traits && !traits->dynamic) {
        try {
            static_metrics_solved(c, registration(engine), stages, result);
        } catch (const std::exception& e) {
            result.failures.push_back({Stage::start, 0.0, e.what()});
        }
        return result;
    }
    // The model refuses a dt above its estimate before any stage runs: the job's one result.
    if (traits && traits->refuses_unstable_dt) {
        try {
            registration(engine).require_stable_dt(c.scene, c.run);
        } catch (const StabilityRefusal& e) {
            result.refused = true;
            result.metrics.push_back({metric_name(MetricFamilyId::refused), 1.0});
            result.failures.push_back({Stage::start, 0.0, e.what()});
            return result;
        } catch (const std::exception& e) {
            result.failures.push_back({Stage::start, 0.0, e.what()});
            return result;
        }
    }
    static_metrics_by_relaxation(c, engine, stages, result);
    if (stages.dynamic) dynamic_run(c, engine, record, result);
    if (stages.order) order_metric(c, engine, result);
    return result;
}

std::vector<EngineResult> run_jobs(const std::vector<RunJob>& jobs, int threads,
                                   const std::function<void(int, int, const RunJob&)>& progress,
                                   const RecordOptions& record, Progress* shown) {
    std::vector<EngineResult> results(jobs.size());
    std::mutex lock;
    int done = 0;
    expect_jobs(shown, static_cast<int>(jobs.size()));
    parallel_for(static_cast<int>(jobs.size()), threads, [&](int i) {
        {
            const ProgressJob job(shown, jobs[i].spec->name + " " + jobs[i].engine);
            results[i] = run_engine(*jobs[i].spec, jobs[i].engine, record, jobs[i].stages);
        }
        std::lock_guard guard(lock);
        ++done;
        if (progress) progress(done, static_cast<int>(jobs.size()), jobs[i]);
    });
    return results;
}

std::vector<FailureRow> failure_rows(const std::vector<EngineResult>& results) {
    std::vector<FailureRow> rows;
    for (const auto& r : results)
        for (const auto& f : r.failures)
            rows.push_back({r.case_name, r.engine, std::string(stage_name(f.stage)), f.time, f.message});
    return rows;
}

void prepare_output_folder(const std::filesystem::path& out) {
    try {
        const auto probe = output_path(out, {".tramp-write-probe"});
        std::filesystem::create_directories(out);
        csv::write_text_atomic(probe, "");
        std::filesystem::remove(probe);
    } catch (const std::exception& e) {
        throw InputError("cannot write to output folder " + out.string() + ": " + e.what());
    }
}

std::vector<MetricRow> metric_rows(const std::vector<EngineResult>& results) {
    std::vector<MetricRow> rows;
    for (const auto& r : results)
        for (const auto& m : r.metrics) rows.push_back({r.case_name, r.engine, m.name, m.value});
    return rows;
}

namespace {

void write_snapshots(const std::filesystem::path& path, const std::vector<Snapshot>& snapshots) {
    if (snapshots.empty()) return;
    std::vector<ReplayRow> rows;
    for (const Snapshot& s : snapshots)
        for (int i = 0; i < s.positions.size(); ++i) rows.push_back({s.time, i, s.positions.at(i), s.ball_position});
    write_replay(path, rows);
}

}  // namespace

void write_trajectories(const std::filesystem::path& out, const std::vector<EngineResult>& results) {
    for (const auto& r : results) {
        if (r.samples == 0) {
            // A job that failed before its run leaves no trajectory: an older run's must not stand in.
            if (!r.failures.empty())
                for (const char* name : {"ball.csv", "snapshots.csv", "replay.csv"})
                    std::filesystem::remove(output_path(out, {r.case_name, r.engine, name}));
            continue;
        }
        // ball.csv was written during the run (runs/ball_csv.hpp).
        std::filesystem::create_directories(output_path(out, {r.case_name, r.engine}));
        write_snapshots(output_path(out, {r.case_name, r.engine, "snapshots.csv"}), r.snapshots);
        // A run without a ball has no replay; an older run's must not stand in for it.
        const auto replay = output_path(out, {r.case_name, r.engine, "replay.csv"});
        if (r.replay.empty())
            std::filesystem::remove(replay);
        else
            write_replay(replay, r.replay);
    }
}

}  // namespace tramp
