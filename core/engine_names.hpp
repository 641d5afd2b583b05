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

// Where the numbers of every source a check reads come from (docs/engines.md#lineage): the
// engines, the converged truth and the baseline. Sources of one `code` move together under a defect
// in it, so a consensus counts codes, not sources; a `study` (another contact law) takes part only
// through its own checks and adds no weight. `probe` is the engine whose runs stand for the source
// in a finite difference (the truth is integrated by the model's force code; the baseline, the
// model at the blessed commit, cannot be run again: empty). A `twin` probe is another code that
// agrees with the source to round-off: its runs start where the consensus is and move toward the
// suspect, where the source's own start at the suspect and move back.
struct Lineage {
    std::string_view source;
    std::string_view code;
    bool study;
    std::string_view probe;
    bool twin = false;
};

inline constexpr std::array<Lineage, 7> kLineages = {{
    {"model", "the model's force code (model/)", false, "model"},
    {"converged", "the model's force code (model/)", false, "model"},
    // Bullet with the penalty ball agrees with the model to round-off at one dt: the model's
    // derivatives are its own, for a tenth of the cost.
    {"bullet", "Bullet 3.24 with the penalty ball of reference/", false, "model", true},
    {"bullet_native", "Bullet 3.24's own constraint contact (reference/)", true, "bullet_native"},
    {"mujoco", "MuJoCo 2.2.2 (mujoco/)", false, "mujoco"},
    {"exact", "the Newton solve of exact/", false, "exact"},
    {"baseline", "the model at the commit that blessed baseline.csv", false, ""},
}};

// The lineage of a source, or null for one that is not a source (a stated figure).
constexpr const Lineage* lineage_of(std::string_view source) {
    for (const Lineage& l : kLineages)
        if (l.source == source) return &l;
    return nullptr;
}

// "model, bullet, bullet_native, mujoco, exact", for messages.
inline std::string engine_list() {
    std::string list;
    for (const EngineName& e : kEngines) (list += list.empty() ? "" : ", ") += e.name;
    return list;
}

}  // namespace tramp
