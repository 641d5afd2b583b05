#include "runs/engine_factory.hpp"

#include "exact/registration.hpp"
#include "modal/registration.hpp"
#include "model/registration.hpp"
#include "runs/memory_estimate.hpp"
#ifdef TRAMP_WITH_BULLET
#include "reference/registration.hpp"
#endif
#ifdef TRAMP_WITH_MUJOCO
#include "mujoco/registration.hpp"
#endif

#include <array>
#include <stdexcept>

namespace tramp {

namespace {

// Each engine's row in kEngines' order; null for one this build leaves out.
std::array<const EngineRegistration*, kEngines.size()> gather_rows() {
    std::array<const EngineRegistration*, kEngines.size()> rows{};
    for (const EngineRegistration* r :
         {&model_registration(), &exact_registration(), &modal_registration(), &modal_exact_registration()})
        rows[static_cast<std::size_t>(r->id)] = r;
#ifdef TRAMP_WITH_BULLET
    for (const EngineRegistration* r : {&bullet_registration(), &bullet_native_registration()})
        rows[static_cast<std::size_t>(r->id)] = r;
#endif
#ifdef TRAMP_WITH_MUJOCO
    rows[static_cast<std::size_t>(EngineId::mujoco)] = &mujoco_registration();
#endif
    return rows;
}

const std::array<const EngineRegistration*, kEngines.size()>& rows() {
    static const auto gathered = gather_rows();
    return gathered;
}

const char* build_option(EngineId id) { return id == EngineId::mujoco ? "TRAMP_WITH_MUJOCO" : "TRAMP_WITH_BULLET"; }

}  // namespace

const EngineRegistration* registration_of(EngineId id) { return rows()[static_cast<std::size_t>(id)]; }

const EngineRegistration& registration(const std::string& engine) {
    const auto id = engine_id(engine);
    if (!id) throw std::invalid_argument("'" + engine + "' is not an engine (engines: " + engine_list() + ")");
    const EngineRegistration* r = registration_of(*id);
    if (!r) throw std::invalid_argument("engine '" + engine + "' is not built (" + build_option(*id) + "=OFF)");
    return *r;
}

bool bullet_available() { return registration_of(EngineId::bullet) != nullptr; }

bool mujoco_available() { return registration_of(EngineId::mujoco) != nullptr; }

std::string engine_refusal(const std::string& engine, const Scene& scene, const std::string& integrator,
                           double duration_s) {
    if (const auto id = engine_id(engine); id && registration_of(*id))
        if (std::string why = registration_of(*id)->refusal(scene, integrator, duration_s); !why.empty()) return why;
    return memory_refusal(engine, scene, integrator, available_memory());
}

std::unique_ptr<Engine> make_engine(const std::string& engine, const Scene& scene, const RunSettings& run) {
    const EngineRegistration& r = registration(engine);
    if (!r.make) throw std::invalid_argument("engine '" + engine + "' is not a dynamic engine");
    return r.make(scene, run);
}

double stable_dt(EngineId id, const Scene& scene, const std::string& integrator, double duration) {
    const EngineRegistration* r = registration_of(id);
    return r ? r->stable_dt(scene, integrator, duration) : INFINITY;
}

}  // namespace tramp
