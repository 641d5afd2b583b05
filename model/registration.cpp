#include "model/registration.hpp"

#include "model/forces.hpp"
#include "model/integrators/contact_substep.hpp"
#include "model/integrators/integrator.hpp"
#include "model/integrators/stability.hpp"
#include "model/integrators/symplectic_euler.hpp"
#include "model/model_engine.hpp"

#include <algorithm>

namespace tramp {

namespace {

constexpr bool every_integrator_has_its_memory_figure() {
    for (std::size_t i = 0; i < kIntegratorNames.size(); ++i)
        if (kModelBytesPerNode[i].integrator != kIntegratorNames[i] || !(kModelBytesPerNode[i].bytes_per_node > 0))
            return false;
    return true;
}
static_assert(every_integrator_has_its_memory_figure(),
              "kModelBytesPerNode holds one measured figure per integrator of kIntegratorNames, in its order");

std::unique_ptr<Engine> make(const Scene& scene, const RunSettings& run) {
    return std::make_unique<ModelEngine>(scene, run);
}

const std::string& scheme(const std::string& integrator) {
    static const std::string seed = "symplectic_euler";
    return integrator.empty() ? seed : integrator;
}

// 15% over the measured figure, for a scene of several nets and a ball in contact.
double memory_bytes(const Scene& scene, const std::string& integrator) {
    const std::string& name = scheme(integrator);
    for (const IntegratorMemory& m : kModelBytesPerNode)
        if (m.integrator == name) return 1.15 * m.bytes_per_node * static_cast<double>(scene.total_nodes());
    make_integrator(name);  // throws std::invalid_argument naming the known integrators
    return 0;
}

// An error-controlled scheme's dt is a sampling interval, which no stability condition limits.
double stable_dt(const Scene& scene, const std::string& integrator, double duration) {
    const auto scheme_made = make_integrator(scheme(integrator));
    return scheme_made->error_controlled() ? INFINITY : scheme_made->dt_limit(scene, duration);
}

void check_dt(const Scene& scene, const RunSettings& run) {
    require_stable_step(scene, run, *make_integrator(run.integrator, run.tolerance));
}

int substeps(const Scene& scene, double dt, const std::string& integrator) {
    return scheme(integrator) == "contact_substep" ? ContactSubstep::substeps(scene, dt) : 1;
}

CodePaths code_paths(const Scene& scene, const RunSettings& run) {
    CodePaths paths;
    // The integrator the model builds for the case, not its name: automatic passes are its default.
    const auto integrator = make_integrator(run.integrator);
    paths.row_sweep = dynamic_cast<const SymplecticEuler*>(integrator.get()) != nullptr &&
        SymplecticEuler::sweeps_rows(scene.total_nodes());
    for (const auto& t : scene.trampolines)
        paths.net_threads = std::max(paths.net_threads, threads_for_net(run.threads, t.node_count()));
    return paths;
}

// The model's force code and one of its integrators, stepping any span from any state.
class ModelSpanStepper final : public SpanStepper {
public:
    ModelSpanStepper(const Scene& scene, const std::string& integrator)
        : model_(scene, 1), integrator_(make_integrator(integrator)) {}
    void step(State& state, double span, bool ball_free) override {
        integrator_->step(model_, ball_free ? model_.ball_inverse_mass() : 0.0, state, span);
    }

private:
    const ForceModel model_;
    std::unique_ptr<Integrator> integrator_;
};

std::unique_ptr<SpanStepper> span_stepper(const Scene& scene, const std::string& integrator) {
    return std::make_unique<ModelSpanStepper>(scene, integrator);
}

// Measured with `tramp run --case seed_drop --engine model --set dt=0.0005` at n = 81 and 201
// (symplectic Euler, one thread): 4.3e-9 and 4.6e-9 s a node-step, integration and observation;
// 6e-9 with the margin. A scheme that evaluates the forces s times a step costs about s times
// that (rk4 4, the contact schemes at most 4 between contacts); implicit Euler's Newton step is
// counted as 4 too (an estimate, not measured).
double node_step_seconds(const Scene&, const std::string& integrator) {
    constexpr double kOneForceEvaluation = 6e-9;
    const bool one = integrator.empty() || integrator == "symplectic_euler" || integrator == "velocity_verlet";
    return (one ? 1 : 4) * kOneForceEvaluation;
}

}  // namespace

const EngineRegistration& model_registration() {
    static const EngineRegistration row = [] {
        EngineRegistration r(EngineId::model);
        r.make = make;
        r.memory_bytes = memory_bytes;
        r.node_step_seconds = node_step_seconds;
        r.stable_dt = stable_dt;
        r.require_stable_dt = check_dt;
        r.substeps = substeps;
        r.code_paths = code_paths;
        r.span_stepper = span_stepper;
        return r;
    }();
    return row;
}

}  // namespace tramp
