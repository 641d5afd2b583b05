// What an engine folder tells the suite about itself, beside its traits (core/engine_names.hpp):
// how to build it, what it refuses and why, the memory it takes, the dt its stability estimate
// allows, which of its own code paths a case takes, and its version. Each engine folder defines its
// one row (`model/registration.cpp`, `exact/registration.cpp`, `reference/registration.cpp`,
// `mujoco/registration.cpp`, `modal/registration.cpp`, `independent/registration.cpp`); `runs/engine_factory` gathers the rows and is the one place that
// builds an engine or asks one of these questions, so no other folder includes an engine's code.
#pragma once

#include "core/engine.hpp"
#include "core/metric_families.hpp"
#include "core/scene.hpp"
#include "core/span_stepper.hpp"
#include "core/state.hpp"

#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace tramp {

// A static engine's answer to one equilibrium problem.
struct StaticSolution {
    bool converged = false;
    State state;  // positions at the solution (velocities zero)
    std::string failure;  // why it did not converge
};

// A metric an engine measured with its own observation (docs/metrics.md's name), and the error
// it states for its value, in the metric's unit.
struct OwnMeasure {
    std::string name;
    double value = 0;
    double error = 0;
};

// The dynamic stage of an engine that observes its own run instead of yielding a State per dt to
// runs/metrics: its metrics with their errors, and the steps it took.
struct OwnObservation {
    std::vector<OwnMeasure> measures;
    long steps = 0;
};

// One static stage of an engine that solves and observes its equilibria itself: its metrics with
// their errors, or why the stage has no problem here (a note) or failed (a row of failures.csv).
struct OwnStaticStage {
    std::vector<OwnMeasure> measures;
    std::string note;  // "not defined: …" or "not computed: …"
    std::string failure;
};

// The code paths of an engine that the coverage of scene features asks about: whether it steps
// the case by its row sweep (the model's fast path for big nets) and the most threads it gives
// one net.
struct CodePaths {
    bool row_sweep = false;
    int net_threads = 1;
};

// The answers of an engine that has nothing to say to a question: no refusal, no stability
// estimate, no substeps, no code paths of its own, no span stepper, no library.
namespace registration_defaults {
inline std::string no_refusal(const Scene&, const std::string&, double) { return {}; }
inline std::string no_static_refusal(const Scene&, Stage) { return {}; }
inline double any_dt(const Scene&, const std::string&, double) { return INFINITY; }
inline int one_step(const Scene&, double, const std::string&) { return 1; }
inline CodePaths plain_paths(const Scene&, const RunSettings&) { return {}; }
inline std::unique_ptr<SpanStepper> no_span_stepper(const Scene&, const std::string&) { return nullptr; }
inline std::string own_code() { return {}; }
}  // namespace registration_defaults

// A row starts with the defaults above; an engine's folder sets what it answers itself.
struct EngineRegistration {
    explicit EngineRegistration(EngineId engine) : id(engine) {}

    EngineId id;
    // Builds the engine to step `scene`; null for a static engine. Throws std::invalid_argument for
    // a scene or settings it refuses (StabilityRefusal for an unstable dt).
    std::unique_ptr<Engine> (*make)(const Scene& scene, const RunSettings& run) = nullptr;
    // Solves an equilibrium problem; null for a dynamic engine.
    StaticSolution (*solve_static)(const Scene& problem) = nullptr;
    // Why it cannot represent the scene with `integrator` (empty: the case's default) over a run of
    // `duration_s` s (infinity: unbounded), before it is built; empty when it can. The memory
    // refusal, which every engine shares, is runs/'s.
    std::string (*refusal)(const Scene& scene, const std::string& integrator,
                           double duration_s) = registration_defaults::no_refusal;
    // Bytes it holds at its peak on `scene` with `integrator`, with a margin over what was measured;
    // every engine states it (tests/runs/engine_factory_test.cpp).
    double (*memory_bytes)(const Scene& scene, const std::string& integrator) = nullptr;
    // CPU seconds one step takes per node of `scene` with `integrator`, observation included, with a
    // margin over what was measured (runs/time_estimate.hpp refuses a run past a minute by it); null
    // for an engine with no figure, whose runs are not timed in advance. An engine that observes its
    // own run at steps of its own choosing (`observe_dynamic`) states it per node and simulated
    // second: its steps are not known before it runs.
    double (*node_step_seconds)(const Scene& scene, const std::string& integrator) = nullptr;
    // The largest dt its stability estimate accepts for a run of `duration` s (infinity: no
    // estimate, the engine takes any dt).
    double (*stable_dt)(const Scene& scene, const std::string& integrator,
                        double duration) = registration_defaults::any_dt;
    // Throws StabilityRefusal when its estimate refuses `run.dt` for `run.duration` s with
    // `run.integrator`, std::invalid_argument for a dt that is no positive finite number; null
    // when it refuses no dt (EngineTraits::refuses_unstable_dt says which).
    void (*require_stable_dt)(const Scene& scene, const RunSettings& run) = nullptr;
    // The number of substeps its step takes at `dt` near contact with `integrator` (1 for a step
    // that does not substep).
    int (*substeps)(const Scene& scene, double dt, const std::string& integrator) = registration_defaults::one_step;
    CodePaths (*code_paths)(const Scene& scene, const RunSettings& run) = registration_defaults::plain_paths;
    // A stepper of any span with `integrator` on `scene` (one thread); null for an engine without one.
    std::unique_ptr<SpanStepper> (*span_stepper)(const Scene& scene, const std::string& integrator) =
        registration_defaults::no_span_stepper;
    // "Bullet 3.24", "MuJoCo 2.2.2": the library it runs on; empty for code of this repository.
    std::string (*version)() = registration_defaults::own_code;
    // Runs the dynamic stage of `scene` for `run.duration` s and observes it itself (docs/engines.md,
    // `independent`); null for an engine whose States runs/metrics observes. Throws
    // SimulationError for a run that blew up.
    OwnObservation (*observe_dynamic)(const Scene& scene, const RunSettings& run) = nullptr;
    // Solves and observes the static stage `stage` (Stage::rest or Stage::loaded) of `scene` itself
    // (docs/engines.md, `independent`); null for an engine whose static states runs/ measures.
    OwnStaticStage (*observe_static)(const Scene& scene, Stage stage) = nullptr;
    // Why its cost rule refuses that stage of `scene` before it runs; empty when it runs it.
    std::string (*static_refusal)(const Scene& scene, Stage stage) = registration_defaults::no_static_refusal;
};

}  // namespace tramp
