// The engines, by the names the case tables, the command line and the output folders use
// (docs/engines.md). The one list: its order is the order reports show engines in.
#pragma once

#include <algorithm>
#include <array>
#include <string>
#include <string_view>

namespace tramp {

struct EngineName {
    std::string_view name;
    bool dynamic;  // steps a scene in time (every engine but `exact`, which solves statics)
};

inline constexpr std::array<EngineName, 5> kEngines = {{
    {"model", true},  // the hand-written net (model/)
    {"bullet", true},  // Bullet with the penalty ball (reference/)
    {"bullet_native", true},  // Bullet's own constraint contact, a contact-law study (reference/)
    {"mujoco", true},  // MuJoCo 2.2.2 (mujoco/)
    {"exact", false},  // static equilibria by Newton (exact/)
}};

// Position in kEngines, or kEngines.size() for a name that is not an engine.
constexpr std::size_t engine_rank(std::string_view name) {
    for (std::size_t i = 0; i < kEngines.size(); ++i)
        if (kEngines[i].name == name) return i;
    return kEngines.size();
}

constexpr bool is_engine(std::string_view name) { return engine_rank(name) < kEngines.size(); }

// "model, bullet, bullet_native, mujoco, exact", for messages.
inline std::string engine_list() {
    std::string list;
    for (const EngineName& e : kEngines) (list += list.empty() ? "" : ", ") += e.name;
    return list;
}

}  // namespace tramp
