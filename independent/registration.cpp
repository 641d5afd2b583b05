#include "independent/registration.hpp"

#include "independent/independent_run.hpp"
#include "independent/static_run.hpp"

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

// CPU seconds per node and simulated second, its three runs and their observation: measured with
// `tramp run --engine independent` on seed_drop (49 nodes × 3 s, 0.44 s: 3.0e-3) and big_drop
// (3721 nodes × 0.6 s, 21.2 s: 9.5e-3; more nodes in contact at once cost more per node), 1.2e-2
// with the margin. Its cost rule (kMostNodeSeconds) then keeps every run it admits below 36 s.
double node_second_seconds(const Scene&, const std::string&) { return 1.2e-2; }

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
        r.observe_static = independent::observe_static;
        r.static_refusal = independent::static_cost_refusal;
        r.refusal = independent::cost_refusal;
        r.version = version;
        r.node_step_seconds = node_second_seconds;
        return r;
    }();
    return row;
}

}  // namespace tramp
