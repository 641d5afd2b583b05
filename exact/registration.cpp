#include "exact/registration.hpp"

#include "exact/equilibrium.hpp"

#include <algorithm>
#include <cmath>

namespace tramp {

namespace {

StaticSolution solve(const Scene& problem) {
    EquilibriumResult r = solve_equilibrium(problem);
    return {r.converged, std::move(r.state), std::move(r.failure)};
}

// Eigen's sparse LDLT of the Newton step fills in like nodes·log2(nodes) on a grid: 444 B per node
// and bit of log2 on a 101 × 101 net, 490 B on a 201 × 201 one (peak address space over nodes),
// with 15% added.
double memory_bytes(const Scene& scene, const std::string&) {
    const double nodes = static_cast<double>(scene.total_nodes());
    return 1.15 * 500 * nodes * std::log2(std::max(2.0, nodes));
}

}  // namespace

const EngineRegistration& exact_registration() {
    static const EngineRegistration row = [] {
        EngineRegistration r(EngineId::exact);
        r.solve_static = solve;
        r.memory_bytes = memory_bytes;
        return r;
    }();
    return row;
}

}  // namespace tramp
