#include "mujoco/registration.hpp"

#include "mujoco/mujoco_engine.hpp"

namespace tramp {

namespace {

std::unique_ptr<Engine> make(const Scene& scene, const RunSettings& run) { return make_mujoco_engine(scene, run); }

std::string refusal(const Scene& scene, const std::string& integrator, double) {
    if (std::string why = mujoco_refusal(scene); !why.empty()) return why;
    return integrator.empty() ? std::string() : mujoco_integrator_refusal(integrator);
}

// mjData's buffer and stack as mj_makeData allocates them, and 10% for mjModel and the compiler
// (the address-space peak was 3% to 9% above the two on 31 × 31 to 61 × 61 nets).
double memory_bytes(const Scene& scene, const std::string&) {
    const MujocoSizes s = mujoco_sizes(scene);
    return 1.1 * (static_cast<double>(s.data_buffer_bytes) + 8.0 * static_cast<double>(s.nstack));
}

// Measured with `tramp run --case seed_drop --engine mujoco` at n = 41 and 71 (Euler): 4.2e-7 and
// 4.5e-7 s a node-step; 5e-7 with the margin, four times that for RK4 (four evaluations a step).
double node_step_seconds(const Scene&, const std::string& integrator) { return (integrator == "rk4" ? 4 : 1) * 5e-7; }

}  // namespace

const EngineRegistration& mujoco_registration() {
    static const EngineRegistration row = [] {
        EngineRegistration r(EngineId::mujoco);
        r.make = make;
        r.refusal = refusal;
        r.memory_bytes = memory_bytes;
        r.node_step_seconds = node_step_seconds;
        r.version = mujoco_version;
        return r;
    }();
    return row;
}

}  // namespace tramp
