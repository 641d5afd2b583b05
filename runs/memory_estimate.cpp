#include "runs/memory_estimate.hpp"

#include "core/byte_size.hpp"
#include "core/engine_names.hpp"
#ifdef TRAMP_WITH_MUJOCO
#include "mujoco/mujoco_engine.hpp"
#endif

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

// Bytes per node of engine `model`, by integrator: the address-space peak of building a
// 1001 × 1001 net and taking 3 steps, less the process's own, over its 1 002 001 nodes (88, 152,
// 152, 392, 488 and 862 B), with 15% added for a scene of several nets and a ball in contact.
double model_bytes_per_node(const std::string& integrator) {
    static const std::map<std::string, double> measured = {
        {"symplectic_euler", 88}, {"velocity_verlet", 152}, {"contact_substep", 152}, {"rk4", 392},
        {"contact_events", 488},  {"implicit_euler", 862},
    };
    const auto it = measured.find(integrator.empty() ? "symplectic_euler" : integrator);
    return 1.15 * (it == measured.end() ? 862.0 : it->second);
}

// Bullet's soft body (a btSoftBody::Node, its links and the node tree of its collision): 1499 B per
// node measured so on a 1001 × 1001 net, 1671 B on a 301 × 301 one (bullet_native: 1502, 1694 B).
constexpr double kBulletBytesPerNode = 1.15 * 1700;

// Eigen's sparse LDLT of the Newton step fills in like nodes·log2(nodes) on a grid: 444 B per node
// and bit of log2 on a 101 × 101 net, 490 B on a 201 × 201 one (peak address space over nodes).
constexpr double kExactBytesPerNodeBit = 1.15 * 500;

double scene_nodes(const Scene& scene) { return static_cast<double>(scene.total_nodes()); }

// The modal engines hold per net about five dense F × F matrices of doubles (the Laplacian, the
// eigensolver's work and its vectors, the mode shapes), F the free nodes.
double modal_bytes(const Scene& scene) {
    double bytes = 0;
    for (const TrampolineSpec& t : scene.trampolines) bytes += 5 * 8.0 * std::pow((t.n - 2.0) * (t.n - 2.0), 2);
    return bytes;
}

}  // namespace

double engine_memory_bytes(const std::string& engine, const Scene& scene, const std::string& integrator) {
    const double nodes = scene_nodes(scene);
    const auto id = engine_id(engine);
    if (!id) return kBaseBytes;
    switch (*id) {
        case EngineId::model:
            return kBaseBytes + model_bytes_per_node(integrator) * nodes;
        case EngineId::bullet:
        case EngineId::bullet_native:
            return kBaseBytes + kBulletBytesPerNode * nodes;
        case EngineId::modal:
        case EngineId::modal_exact:
            return kBaseBytes + modal_bytes(scene);
        case EngineId::exact:
            return kBaseBytes + kExactBytesPerNodeBit * nodes * std::log2(std::max(2.0, nodes));
        case EngineId::mujoco:
#ifdef TRAMP_WITH_MUJOCO
        {
            // mjData's buffer and stack as mj_makeData allocates them, and 10% for mjModel and the
            // compiler (the address-space peak was 3% to 9% above the two on 31 × 31 to 61 × 61 nets).
            const MujocoSizes s = mujoco_sizes(scene);
            return kBaseBytes + 1.1 * (static_cast<double>(s.data_buffer_bytes) + 8.0 * static_cast<double>(s.nstack));
        }
#else
            break;
#endif
    }
    return kBaseBytes;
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
    // The largest n, every net at it, whose estimate fits: bisection (the estimate grows with n).
    auto at = [&](int n) {
        Scene smaller = scene;
        for (TrampolineSpec& t : smaller.trampolines) t.n = n;
        return engine_memory_bytes(engine, smaller, integrator);
    };
    int fits = 2, fails = 3;
    for (const TrampolineSpec& t : scene.trampolines) fails = std::max(fails, t.n);
    while (fails - fits > 1) {
        const int mid = fits + (fails - fits) / 2;
        (at(mid) <= limit.bytes ? fits : fails) = mid;
    }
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
