#include "independent/registration.hpp"

#include "independent/independent_run.hpp"

#include <algorithm>

namespace tramp {

namespace {

// Two runs of Odeint's Dormand–Prince hold 9 state vectors each of 6 doubles a node, and the
// dense output's 7 more: about 1.5 kB a node, doubled for the vectors the control allocates.
double memory_bytes(const Scene& scene, const std::string&) {
    double nodes = 0;
    for (const TrampolineSpec& t : scene.trampolines) nodes += t.n * t.n;
    return 3000.0 * std::max(1.0, nodes);
}

}  // namespace

const EngineRegistration& independent_registration() {
    static const EngineRegistration row{EngineId::independent,
                                        nullptr,  // no Engine: it yields no State per step
                                        nullptr,
                                        registration_defaults::no_refusal,
                                        memory_bytes,
                                        registration_defaults::any_dt,
                                        nullptr,
                                        registration_defaults::one_step,
                                        registration_defaults::plain_paths,
                                        registration_defaults::no_span_stepper,
                                        registration_defaults::own_code,
                                        independent::observe,
                                        independent::cost_refusal};
    return row;
}

}  // namespace tramp
