#include "runs/model_paths.hpp"

#include "runs/engine_factory.hpp"

namespace tramp {

bool model_sweeps_rows(const Scene& scene, const RunSettings& run) {
    return registration_of(EngineId::model)->code_paths(scene, run).row_sweep;
}

int model_net_threads(const Scene& scene, const RunSettings& run) {
    return registration_of(EngineId::model)->code_paths(scene, run).net_threads;
}

}  // namespace tramp
