#include "runs/engine_factory.hpp"

#include "model/model_engine.hpp"
#include "runs/memory_estimate.hpp"
#ifdef TRAMP_WITH_BULLET
#include "reference/bullet_engine.hpp"
#endif
#ifdef TRAMP_WITH_MUJOCO
#include "mujoco/mujoco_engine.hpp"
#endif

#include <stdexcept>

namespace tramp {

bool bullet_available() {
#ifdef TRAMP_WITH_BULLET
    return true;
#else
    return false;
#endif
}

bool mujoco_available() {
#ifdef TRAMP_WITH_MUJOCO
    return true;
#else
    return false;
#endif
}

std::string engine_refusal(const std::string& engine, const Scene& scene, const std::string& integrator) {
#ifdef TRAMP_WITH_MUJOCO
    if (engine == "mujoco") {
        if (std::string why = mujoco_refusal(scene); !why.empty()) return why;
        if (std::string why = integrator.empty() ? std::string() : mujoco_integrator_refusal(integrator); !why.empty())
            return why;
    }
#endif
    return memory_refusal(engine, scene, integrator, available_memory());
}

std::unique_ptr<Engine> make_engine(const std::string& engine, const Scene& scene, const RunSettings& run) {
    if (engine == "model") return std::make_unique<ModelEngine>(scene, run);
#ifdef TRAMP_WITH_BULLET
    if (engine == "bullet") return make_bullet_engine(scene, run);  // the penalty ball
    if (engine == "bullet_native") return make_bullet_native_engine(scene, run);  // Bullet's contact
#else
    if (engine == "bullet" || engine == "bullet_native")
        throw std::invalid_argument("engine '" + engine + "' is not built (TRAMP_WITH_BULLET=OFF)");
#endif
#ifdef TRAMP_WITH_MUJOCO
    if (engine == "mujoco") return make_mujoco_engine(scene, run);
#else
    if (engine == "mujoco") throw std::invalid_argument("engine 'mujoco' is not built (TRAMP_WITH_MUJOCO=OFF)");
#endif
    throw std::invalid_argument("engine '" + engine + "' is not a dynamic engine");
}

}  // namespace tramp
