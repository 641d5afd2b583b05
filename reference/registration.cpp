#include "reference/registration.hpp"

#include "reference/bullet_engine.hpp"

namespace tramp {

namespace {

std::unique_ptr<Engine> make_penalty(const Scene& scene, const RunSettings& run) {
    return make_bullet_engine(scene, run);
}

std::unique_ptr<Engine> make_native(const Scene& scene, const RunSettings& run) {
    return make_bullet_native_engine(scene, run);
}

// Bullet's soft body (a btSoftBody::Node, its links and the node tree of its collision): 1499 B per
// node measured so on a 1001 × 1001 net, 1671 B on a 301 × 301 one (bullet_native: 1502, 1694 B),
// with 15% added.
double memory_bytes(const Scene& scene, const std::string&) {
    return 1.15 * 1700 * static_cast<double>(scene.total_nodes());
}

// Measured with `tramp run --case seed_loaded --engine bullet` at n = 21, 41, 81: 1.15e-7, 1.23e-7,
// 1.37e-7 s a node-step (cpu_seconds over steps × nodes), and bullet_native on seed_drop at n = 81:
// 2.5e-7; 1.6e-7 and 2.9e-7 with the margin (observation included).
double penalty_node_step_seconds(const Scene&, const std::string&) { return 1.6e-7; }
double native_node_step_seconds(const Scene&, const std::string&) { return 2.9e-7; }

EngineRegistration row(EngineId id, std::unique_ptr<Engine> (*make)(const Scene&, const RunSettings&),
                       double (*node_step_seconds)(const Scene&, const std::string&)) {
    EngineRegistration r(id);
    r.make = make;
    r.memory_bytes = memory_bytes;
    r.node_step_seconds = node_step_seconds;
    r.version = bullet_version;
    return r;
}

}  // namespace

const EngineRegistration& bullet_registration() {
    static const EngineRegistration r = row(EngineId::bullet, make_penalty, penalty_node_step_seconds);
    return r;
}

const EngineRegistration& bullet_native_registration() {
    static const EngineRegistration r = row(EngineId::bullet_native, make_native, native_node_step_seconds);
    return r;
}

}  // namespace tramp
