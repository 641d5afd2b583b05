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

// About five dense F × F matrices of doubles per net (the Laplacian, the eigensolver's work and
// its vectors, the mode shapes), F the free nodes.
double memory_bytes(const Scene& scene, const std::string&) {
    double bytes = 0;
    for (const TrampolineSpec& t : scene.trampolines) bytes += 5 * 8.0 * std::pow((t.n - 2.0) * (t.n - 2.0), 2);
    return bytes;
}

}  // namespace

// Dynamic, with no stability estimate, substeps, code paths or library of their own: the defaults.
const EngineRegistration& modal_registration() {
    static const EngineRegistration row = [] {
        EngineRegistration r(EngineId::modal);
        r.make = make_modal_engine;
        r.refusal = stepping_refusal;
        r.memory_bytes = memory_bytes;
        return r;
    }();
    return row;
}

const EngineRegistration& modal_exact_registration() {
    static const EngineRegistration row = [] {
        EngineRegistration r(EngineId::modal_exact);
        r.make = make_modal_exact_engine;
        r.refusal = exact_refusal;
        r.memory_bytes = memory_bytes;
        return r;
    }();
    return row;
}

}  // namespace tramp
