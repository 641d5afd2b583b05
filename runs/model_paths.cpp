#include "runs/model_paths.hpp"

#include "model/forces.hpp"
#include "model/integrator.hpp"
#include "model/symplectic_euler.hpp"

#include <algorithm>

namespace tramp {

bool model_sweeps_rows(const Scene& scene, const RunSettings& run) {
    // The integrator the model builds for the case, not its name: automatic passes are its default.
    const auto integrator = make_integrator(run.integrator);
    return dynamic_cast<const SymplecticEuler*>(integrator.get()) != nullptr &&
        SymplecticEuler::sweeps_rows(scene.total_nodes());
}

int model_net_threads(const Scene& scene, const RunSettings& run) {
    int most = 1;
    for (const auto& t : scene.trampolines) most = std::max(most, threads_for_net(run.threads, t.node_count()));
    return most;
}

}  // namespace tramp
