// Engine `model`'s registration row (core/engine_registration.hpp): how the suite builds it and
// what it asks of it — its memory per node by integrator, its stability estimate, its substeps,
// the code paths a case takes (the row sweep, threads per net).
#pragma once

#include "core/engine_registration.hpp"
#include "core/integrator_names.hpp"

#include <array>
#include <string_view>

namespace tramp {

// Bytes per node of engine `model`, by integrator: the address-space peak of building a
// 1001 × 1001 net and taking 3 steps, less the process's own, over its 1 002 001 nodes. One
// figure per scheme of core/integrator_names.hpp in its order: a scheme added without its figure
// fails the static_assert of registration.cpp.
struct IntegratorMemory {
    std::string_view integrator;
    double bytes_per_node;
};
inline constexpr std::array<IntegratorMemory, kIntegratorNames.size()> kModelBytesPerNode = {{
    {"symplectic_euler", 88},
    {"velocity_verlet", 152},
    {"rk4", 392},
    {"implicit_euler", 862},
    {"contact_substep", 152},
    {"contact_events", 488},
    {"adaptive", 776},
}};

const EngineRegistration& model_registration();

}  // namespace tramp
