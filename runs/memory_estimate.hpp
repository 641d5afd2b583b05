// The memory an engine takes for a scene, estimated before anything is built, against the memory
// the process may have: a scene that cannot fit is refused with the estimate and the largest n that
// fits (engine_refusal), instead of an allocation failing half-way through a build (Bullet at
// n = 3001 under a 4 GB address-space limit: a segmentation fault).
#pragma once

#include "core/scene.hpp"

#include <string>

namespace tramp {

// Bytes `engine` holds at its peak on `scene` with `integrator` (empty: the default scheme), with a
// margin over what was measured (memory_estimate.cpp says where each figure comes from).
double engine_memory_bytes(const std::string& engine, const Scene& scene, const std::string& integrator = {});

// The memory this process may still take (bytes) and what limits it: "the cgroup's memory limit",
// "the address-space limit (ulimit -v)" or "physical memory", whichever is least.
struct MemoryLimit {
    double bytes = 0;
    std::string what;
};
MemoryLimit available_memory();

// Empty when the estimate fits `limit`; else one line: the estimate, the limit and the largest n
// (every trampoline of the scene at that n) that fits.
std::string memory_refusal(const std::string& engine, const Scene& scene, const std::string& integrator,
                           const MemoryLimit& limit);

}  // namespace tramp
