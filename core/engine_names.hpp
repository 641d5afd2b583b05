// The engines, by the names the case tables, the command line and the output folders use
// (docs/engines.md), each with its traits: what it is (dynamic or static), the integrators it
// offers and their orders, what it refuses before it is built and why, whether it locates contact
// changes inside a step. The one list: its order is the order reports show engines in. A name is
// parsed into an EngineId (or, for a check's sides, a SourceId) by the lookups below, the one place
// a name is compared as text; a decision that must be taken before an engine is built (a job plan,
// a memory estimate, a derived tolerance's order) reads this table through the id.
#pragma once

#include "core/integrator_names.hpp"

#include <algorithm>
#include <array>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace tramp {

enum class EngineId { model, bullet, bullet_native, mujoco, exact, modal, modal_exact, independent };

// One scheme an engine offers for a case's `integrator` column (core/integrator_names.hpp).
struct IntegratorTraits {
    std::string_view name;
    int order;  // global order of accuracy in dt (docs/integrators.md)
    bool locates_contact_changes;  // finds the instant inside a step at which contact begins or ends
    // The scheme it runs between contact changes at a substep of its own choosing, when it substeps
    // (a derived tolerance halves that substep with this scheme); empty when it does not.
    std::string_view substep_scheme;
    // Chooses its own steps from an error estimate against the case's `tolerance`: its `dt` only
    // samples, so no dt is refused and a study varies the tolerance, not the dt (docs/integrators.md).
    bool error_controlled = false;
};

// The model's schemes, in core/integrator_names.hpp's order (model/integrators/integrator.cpp makes them).
inline constexpr std::array<IntegratorTraits, 7> kModelIntegrators = {{
    {"symplectic_euler", 1, false, ""},
    {"velocity_verlet", 2, false, ""},
    {"rk4", 4, false, ""},
    {"implicit_euler", 1, false, ""},
    {"contact_substep", 2, false, "velocity_verlet"},  // velocity Verlet at a substep near contact
    {"contact_events", 5, true, ""},  // Dormand–Prince 5 stopped at each contact change
    {"adaptive", 5, true, "", true},  // Dormand–Prince 5(4), its step following its error estimate
}};

// MuJoCo 2.2.2's counterparts: its Euler (semi-implicit, first order) and its RK4.
inline constexpr std::array<IntegratorTraits, 2> kMujocoIntegrators = {{
    {"symplectic_euler", 1, false, ""},
    {"rk4", 4, false, ""},
}};

// Engine `modal`'s: each scheme's one-step matrix on a net without contact (modal/step_map.hpp),
// of the model's orders; contact_substep is velocity Verlet's step there and contact_events
// Dormand–Prince's at dt, and neither has a contact change to locate.
inline constexpr std::array<IntegratorTraits, 6> kModalIntegrators = {{
    {"symplectic_euler", 1, false, ""},
    {"velocity_verlet", 2, false, ""},
    {"rk4", 4, false, ""},
    {"implicit_euler", 1, false, ""},
    {"contact_substep", 2, false, ""},
    {"contact_events", 5, false, ""},
}};

// What `modal` and `modal_exact` refuse (modal/modal_refusal.hpp).
inline constexpr std::string_view kModalRefuses =
    "a net with rest_length or damping, a ball that can reach a node within the run, a net of more than 900 free "
    "nodes (the dense eigensolver's size rule), and for modal an integrator it has no one-step map for";

struct EngineTraits {
    EngineId id;
    std::string_view name;
    bool dynamic;  // steps a scene in time (every engine but `exact`, which solves statics)
    // The schemes a case may name; empty when the engine ignores the case's integrator and runs
    // its own step, of order `own_order` (0 for a static engine).
    std::span<const IntegratorTraits> integrators;
    int own_order;
    // Refuses a dt above its own stability estimate (model/integrators/stability.hpp) before any stage runs:
    // an explicit scheme there blows up, and the run would measure the blow-up, not the physics.
    bool refuses_unstable_dt;
    // What else it refuses before it is built, and why; empty for nothing else (every engine
    // refuses a scene whose memory estimate exceeds what the process may have:
    // runs/memory_estimate.hpp).
    std::string_view refuses;
    // The label of its own step where it offers no schemes (the integrator column of a sweep or a
    // bench row): `deformable`, Bullet's deformable solver; empty for an engine that offers schemes.
    std::string_view own_step = "";

    // The integrator `name` among those it offers, or null.
    constexpr const IntegratorTraits* integrator(std::string_view scheme) const {
        for (const IntegratorTraits& i : integrators)
            if (i.name == scheme) return &i;
        return nullptr;
    }
    // The order of its step with `scheme`: the scheme's own when it offers it, else its own step's.
    constexpr int order(std::string_view scheme) const {
        const IntegratorTraits* i = integrator(scheme);
        return i ? i->order : own_order;
    }
    // The schemes a study of its speed or error runs it with: those it offers, else its own step.
    std::vector<std::string> schemes() const {
        if (integrators.empty()) return {std::string(own_step)};
        std::vector<std::string> names;
        for (const IntegratorTraits& i : integrators) names.emplace_back(i.name);
        return names;
    }
    // Whether `scheme`, as it runs it, chooses its own steps from an error estimate (false for a
    // scheme it does not offer: its own step is fixed).
    constexpr bool error_controlled(std::string_view scheme) const {
        const IntegratorTraits* i = integrator(scheme);
        return i && i->error_controlled;
    }
    constexpr bool locates_contact_changes() const {
        return std::any_of(integrators.begin(), integrators.end(),
                           [](const IntegratorTraits& i) { return i.locates_contact_changes; });
    }
};

inline constexpr std::array<EngineTraits, 8> kEngines = {{
    // the hand-written net (model/)
    {EngineId::model, "model", true, kModelIntegrators, 1, true, ""},
    // Bullet with the penalty ball (reference/): its deformable solver's first-order step
    {EngineId::bullet, "bullet", true, {}, 1, false, "", "deformable"},
    // Bullet's own constraint contact, a contact-law study (reference/)
    {EngineId::bullet_native, "bullet_native", true, {}, 1, false, "", "deformable"},
    // MuJoCo 2.2.2 (mujoco/)
    {EngineId::mujoco, "mujoco", true, kMujocoIntegrators, 1, false,
     "a scene beyond MuJoCo 2.2.2's size limits (it would not compile the model), an integrator it "
     "has no counterpart for"},
    // static equilibria by Newton (exact/)
    {EngineId::exact, "exact", false, {}, 0, false, ""},
    // the case's scheme mode by mode on a linear net (modal/)
    {EngineId::modal, "modal", true, kModalIntegrators, 1, false, kModalRefuses},
    // the exact motion of a linear net, mode by mode (modal/): no step, so no order
    {EngineId::modal_exact, "modal_exact", true, {}, 0, false, kModalRefuses},
    // the dynamic stage written again, integrated by Boost.Odeint's Dormand–Prince 5(4) with its
    // contact changes located, observed by its own code (independent/)
    {EngineId::independent,
     "independent",
     true,
     {},
     5,
     false,
     "a scene above its cost rule (nodes × simulated seconds, independent/independent_run.hpp)",
     "dopri5_events"},
}};

constexpr bool ids_follow_the_list() {
    for (std::size_t i = 0; i < kEngines.size(); ++i)
        if (static_cast<std::size_t>(kEngines[i].id) != i) return false;
    for (std::size_t i = 0; i < kModelIntegrators.size(); ++i)
        if (kModelIntegrators[i].name != kIntegratorNames[i]) return false;
    return kModelIntegrators.size() == kIntegratorNames.size();
}
static_assert(ids_follow_the_list(), "kEngines in EngineId's order; the model offers kIntegratorNames in order");

constexpr const EngineTraits& engine_traits(EngineId id) { return kEngines[static_cast<std::size_t>(id)]; }

// The engine named `name`, or nothing for a name that is not an engine.
constexpr std::optional<EngineId> engine_id(std::string_view name) {
    for (const EngineTraits& e : kEngines)
        if (e.name == name) return e.id;
    return std::nullopt;
}

// The traits of the engine named `name`, or null for a name that is not an engine.
constexpr const EngineTraits* find_engine(std::string_view name) {
    const auto id = engine_id(name);
    return id ? &engine_traits(*id) : nullptr;
}

// Position in kEngines, or kEngines.size() for a name that is not an engine.
constexpr std::size_t engine_rank(std::string_view name) {
    const auto id = engine_id(name);
    return id ? static_cast<std::size_t>(*id) : kEngines.size();
}

constexpr bool is_engine(std::string_view name) { return engine_id(name).has_value(); }

// Whether `names` (a case's engines column, a flag's list) holds engine `id`.
template <class Names>
bool lists_engine(const Names& names, EngineId id) {
    return std::any_of(names.begin(), names.end(), [id](const auto& n) { return engine_id(n) == id; });
}

// Where the numbers of every source a check reads come from (docs/engines.md#lineage): the
// engines, the converged truth and the baseline. Sources of one `code` move together under a defect
// in it, so a consensus counts codes, not sources; a `study` (another contact law) takes part only
// through its own checks and adds no weight. `probe` is the engine whose runs stand for the source
// in a finite difference (the truth is integrated by the model's force code; the baseline, the
// model at the blessed commit, cannot be run again: empty). A `twin` probe is another code that
// agrees with the source to round-off: its runs start where the consensus is and move toward the
// suspect, where the source's own start at the suspect and move back. A source with its
// `own_observation` that stands against the others may be right where their shared observation is
// wrong.
struct Lineage {
    std::string_view source;
    std::string_view code;
    bool study;
    std::string_view probe;
    bool twin = false;
    // Observes its runs by code of its own (docs/engines.md): every other source's metrics come
    // through the shared observation (runs/metrics, runs/static_problem, core/observables).
    bool own_observation = false;
};

inline constexpr std::array<Lineage, 10> kLineages = {{
    {"model", "the model's force code (model/)", false, "model"},
    {"converged", "the model's force code (model/)", false, "model"},
    // Bullet with the penalty ball agrees with the model to round-off at one dt: the model's
    // derivatives are its own, for a tenth of the cost.
    {"bullet", "Bullet 3.24 with the penalty ball of reference/", false, "model", true},
    {"bullet_native", "Bullet 3.24's own constraint contact (reference/)", true, "bullet_native"},
    {"mujoco", "MuJoCo 2.2.2 (mujoco/)", false, "mujoco"},
    {"exact", "the Newton solve of exact/", false, "exact"},
    // Both modal engines are one code: the eigendecomposition of modal/, none of the model's.
    {"modal", "the modal solution of modal/ (core/ and Eigen alone)", false, "modal"},
    {"modal_exact", "the modal solution of modal/ (core/ and Eigen alone)", false, "modal_exact"},
    // No probe: it runs no Engine that a finite difference could step.
    {"independent", "the Odeint integration and own observation of independent/", false, "", false, true},
    {"baseline", "the model at the commit that blessed baseline.csv", false, ""},
}};

// The lineage of a source, or null for one that is not a source (a stated figure).
constexpr const Lineage* lineage_of(std::string_view source) {
    for (const Lineage& l : kLineages)
        if (l.source == source) return &l;
    return nullptr;
}

// The sources a check may read, in kLineages' order: the engines and the two reference words, the
// converged truth (`converged`) and the blessed baseline (`baseline`). A stated figure is a
// number, no source.
enum class SourceId {
    model,
    converged,
    bullet,
    bullet_native,
    mujoco,
    exact,
    modal,
    modal_exact,
    independent,
    baseline
};

// The source named `name`, or nothing for a stated figure or a word that is no source.
constexpr std::optional<SourceId> source_id(std::string_view name) {
    const Lineage* l = lineage_of(name);
    return l ? std::optional(static_cast<SourceId>(l - kLineages.data())) : std::nullopt;
}

// `converged` or `baseline`: a source that is no engine's run of the case.
constexpr bool is_reference_word(std::string_view name) {
    const auto id = source_id(name);
    return id == SourceId::converged || id == SourceId::baseline;
}

// "model, bullet, bullet_native, mujoco, exact, modal, modal_exact, independent", for messages.
inline std::string engine_list() {
    std::string list;
    for (const EngineTraits& e : kEngines) (list += list.empty() ? "" : ", ") += e.name;
    return list;
}

// "model, converged, bullet, bullet_native, mujoco, exact, modal, modal_exact, independent, baseline", for messages.
inline std::string source_list() {
    std::string list;
    for (const Lineage& l : kLineages) (list += list.empty() ? "" : ", ") += l.source;
    return list;
}

}  // namespace tramp
