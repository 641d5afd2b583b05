#include "runs/engine_factory.hpp"

#include "modal/modal_engine.hpp"
#include "modal/modal_refusal.hpp"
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

std::string engine_refusal(const std::string& engine, const Scene& scene, const std::string& integrator,
                           double duration_s) {
    if (const auto id = engine_id(engine); id == EngineId::modal || id == EngineId::modal_exact)
        if (std::string why = modal_refusal(scene, duration_s, integrator, id == EngineId::modal); !why.empty())
            return why;
#ifdef TRAMP_WITH_MUJOCO
    if (engine_id(engine) == EngineId::mujoco) {
        if (std::string why = mujoco_refusal(scene); !why.empty()) return why;
        if (std::string why = integrator.empty() ? std::string() : mujoco_integrator_refusal(integrator); !why.empty())
            return why;
    }
#endif
    return memory_refusal(engine, scene, integrator, available_memory());
}

#if !defined(TRAMP_WITH_BULLET) || !defined(TRAMP_WITH_MUJOCO)
namespace {

[[noreturn]] void not_built(const std::string& engine, const char* option) {
    throw std::invalid_argument("engine '" + engine + "' is not built (" + option + "=OFF)");
}

}  // namespace
#endif

std::unique_ptr<Engine> make_engine(const std::string& engine, const Scene& scene, const RunSettings& run) {
    switch (engine_id(engine).value_or(EngineId::exact)) {
        case EngineId::model:
            return std::make_unique<ModelEngine>(scene, run);
#ifdef TRAMP_WITH_BULLET
        case EngineId::bullet:
            return make_bullet_engine(scene, run);  // the penalty ball
        case EngineId::bullet_native:
            return make_bullet_native_engine(scene, run);  // Bullet's contact
#else
        case EngineId::bullet:
        case EngineId::bullet_native:
            not_built(engine, "TRAMP_WITH_BULLET");
#endif
#ifdef TRAMP_WITH_MUJOCO
        case EngineId::mujoco:
            return make_mujoco_engine(scene, run);
#else
        case EngineId::mujoco:
            not_built(engine, "TRAMP_WITH_MUJOCO");
#endif
        case EngineId::modal:
            return make_modal_engine(scene, run);
        case EngineId::modal_exact:
            return make_modal_exact_engine(scene, run);
        case EngineId::exact:  // static: no engine to step, like a name that is no engine
            break;
    }
    throw std::invalid_argument("engine '" + engine + "' is not a dynamic engine");
}

}  // namespace tramp
