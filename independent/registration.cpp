#include "independent/registration.hpp"

#include "independent/independent_run.hpp"

#include <boost/version.hpp>

#include <algorithm>
#include <string>

namespace tramp {

namespace {

// Two runs of Odeint's Dormand–Prince hold 9 state vectors each of 6 doubles a node, and the
// dense output's 7 more: about 1.5 kB a node, doubled for the vectors the control allocates.
double memory_bytes(const Scene& scene, const std::string&) {
    double nodes = 0;
    for (const TrampolineSpec& t : scene.trampolines) nodes += t.n * t.n;
    return 3000.0 * std::max(1.0, nodes);
}

// "Boost.Odeint (Boost 1.74)": the library that integrates it, as its headers state their version.
std::string version() {
    return "Boost.Odeint (Boost " + std::to_string(BOOST_VERSION / 100000) + "." +
        std::to_string(BOOST_VERSION / 100 % 1000) + ")";
}

}  // namespace

const EngineRegistration& independent_registration() {
    static const EngineRegistration row = [] {
        EngineRegistration r(EngineId::independent);
        // No `make`: it builds no Engine and yields no State per step.
        r.memory_bytes = memory_bytes;
        r.observe_dynamic = independent::observe;
        r.refusal = independent::cost_refusal;
        r.version = version;
        return r;
    }();
    return row;
}

}  // namespace tramp
