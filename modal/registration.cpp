#include "modal/registration.hpp"

#include "modal/modal_engine.hpp"
#include "modal/modal_refusal.hpp"

#include <cmath>

namespace tramp {

namespace {

std::string stepping_refusal(const Scene& scene, const std::string& integrator, double duration_s) {
    return modal_refusal(scene, duration_s, integrator, true);
}

std::string exact_refusal(const Scene& scene, const std::string& integrator, double duration_s) {
    return modal_refusal(scene, duration_s, integrator, false);
}

// Per net about five dense F × F matrices of doubles (the Laplacian, the eigensolver's work and
// its vectors, the mode shapes), F the free nodes.
double memory_bytes(const Scene& scene, const std::string&) {
    double bytes = 0;
    for (const TrampolineSpec& t : scene.trampolines) bytes += 5 * 8.0 * std::pow((t.n - 2.0) * (t.n - 2.0), 2);
    return bytes;
}

EngineRegistration row(EngineId id, std::unique_ptr<Engine> (*make)(const Scene&, const RunSettings&),
                       std::string (*refusal)(const Scene&, const std::string&, double)) {
    EngineRegistration r(id);
    r.make = make;
    r.refusal = refusal;
    r.memory_bytes = memory_bytes;
    return r;
}

}  // namespace

const EngineRegistration& modal_registration() {
    static const EngineRegistration r = row(EngineId::modal, make_modal_engine, stepping_refusal);
    return r;
}

const EngineRegistration& modal_exact_registration() {
    static const EngineRegistration r = row(EngineId::modal_exact, make_modal_exact_engine, exact_refusal);
    return r;
}

}  // namespace tramp
