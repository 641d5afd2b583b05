#include "runs/memory_estimate.hpp"

#include "core/byte_size.hpp"
#include "core/engine_names.hpp"
#include "runs/engine_factory.hpp"
#include "runs/largest_net.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

namespace tramp {

namespace {

// What the process holds before any engine: its libraries (MuJoCo, Bullet, OpenMP), the case tables
// and the output buffers (tramp's peak address space on a 3 × 3 net is 14 to 28 MB).
constexpr double kBaseBytes = 64e6;

}  // namespace

// Each engine's own figure comes from its registration row (the engine's folder says where it was
// measured); a name that is no engine, or an engine not built, holds nothing beyond the process.
double engine_memory_bytes(const std::string& engine, const Scene& scene, const std::string& integrator) {
    const auto id = engine_id(engine);
    const EngineRegistration* r = id ? registration_of(*id) : nullptr;
    return r ? kBaseBytes + r->memory_bytes(scene, integrator) : kBaseBytes;
}

namespace {

// A limit from a cgroup file: a byte count, or none ("max", absent, or v1's "no limit" of ~2^63).
double cgroup_limit(const char* path) {
    std::ifstream in(path);
    std::string text;
    if (!(in >> text) || text == "max") return INFINITY;
    try {
        const double bytes = std::stod(text);
        return bytes > 4e18 ? INFINITY : bytes;
    } catch (const std::exception&) {
        return INFINITY;
    }
}

// The address space this process already maps (VmSize of /proc/self/status), bytes.
double mapped_bytes() {
    std::ifstream in("/proc/self/status");
    for (std::string line; std::getline(in, line);)
        if (line.rfind("VmSize:", 0) == 0) return 1024.0 * std::stod(line.substr(7));
    return 0;
}

}  // namespace

MemoryLimit available_memory() {
    MemoryLimit limit{static_cast<double>(sysconf(_SC_PHYS_PAGES)) * static_cast<double>(sysconf(_SC_PAGESIZE)),
                      "physical memory"};
    const double cgroup = std::min(cgroup_limit("/sys/fs/cgroup/memory.max"),
                                   cgroup_limit("/sys/fs/cgroup/memory/memory.limit_in_bytes"));
    if (cgroup < limit.bytes) limit = {cgroup, "the cgroup's memory limit"};
    rlimit address_space{};
    if (getrlimit(RLIMIT_AS, &address_space) == 0 && address_space.rlim_cur != RLIM_INFINITY) {
        // The limit counts what is mapped already (libraries, thread stacks): only the rest is free.
        const double free = static_cast<double>(address_space.rlim_cur) - mapped_bytes();
        if (free < limit.bytes) limit = {free, "the address-space limit (ulimit -v)"};
    }
    return limit;
}

std::string memory_refusal(const std::string& engine, const Scene& scene, const std::string& integrator,
                           const MemoryLimit& limit) {
    const double bytes = engine_memory_bytes(engine, scene, integrator);
    if (bytes <= limit.bytes) return {};
    const int fits = largest_n_within(
        scene, [&](const Scene& smaller) { return engine_memory_bytes(engine, smaller, integrator); }, limit.bytes);
    std::ostringstream why;
    why << "engine " << engine << " would need about " << gigabytes(bytes) << " of memory for " << scene.total_nodes()
        << " nodes, more than the " << gigabytes(std::max(0.0, limit.bytes)) << " " << limit.what << " leaves; ";
    if (fits >= 3)
        why << "the largest n that fits is " << fits;
    else
        why << "not even n = 3 fits";
    return why.str();
}

}  // namespace tramp
