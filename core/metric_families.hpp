// The metric families of docs/metrics.md, one row each: the stage of a job that produces it, what
// kind of quantity it is, whether it is numbered per contact or flight phase (`apex_k`), how the
// converged truth judges it, and the rule a tolerance derived from the truth follows. The one
// place a metric's properties are decided: everything else parses a name once (`parse_metric`)
// and reads the row, so adding a metric is a row here, its computation in runs/metrics.cpp and its
// section in docs/metrics.md. A name the table does not know parses to nothing; a check on it
// finds no value and is MISSING.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace tramp {

enum class MetricFamilyId {
    rest_sag,
    loaded_sag,
    ball_rest_z,
    refused,
    apex,
    contact_duration,
    touch,
    max_energy_gain,
    passed_through,
    max_contacts,
    steps,
    steps_taken,
    force_evaluations,
    cpu_seconds,
    observe_seconds,
    probe_w,
    probe_w_end,
    net_energy_end,
    observed_order,
};

// The stage of a job (runs/runner.hpp) that produces a metric; `order` runs the case at other dts
// than its own (the order of accuracy, runs/order_of_accuracy.hpp).
enum class Stage { start, rest, loaded, dynamic, order };

// What a metric measures: a count of things (nodes, steps, a trampoline's index), a length (m), a
// duration of simulated time (s), an energy (J), a ratio (dimensionless), a flag (0 or 1), or the
// CPU time of the machine that ran it (s), which no other run reproduces.
enum class MetricKind { count, length, duration, energy, ratio, flag, cpu_time };

// How the converged truth (truth/truth.hpp) judges a metric: not at all (a static metric, which
// `exact` judges; a cost); extrapolated over the dt ladder; by the touch sequence being the same on
// every run; as a maximum over the run; as a statement about the whole run.
enum class TruthRule { none, ladder, touch_sequence, run_maximum, whole_run };

// The phase an indexed family numbers (docs/metrics.md#contact-phases): contact k is phase 2k − 1,
// flight k phase 2k.
enum class PhaseKind { none, contact, flight };

// A tolerance derived from the truth's ladder (truth/derived_tolerance.hpp): equality (a count or
// a flag), relative to the value, or absolute in the metric's unit.
enum class ToleranceRule { equal, relative, absolute };

struct MetricFamily {
    MetricFamilyId id;
    std::string_view name;  // the metric's name, or its prefix before `_k` when indexed
    Stage stage;
    MetricKind kind;
    bool indexed;  // `name_k`, k = 1, 2, … per phase of `phase`
    PhaseKind phase;
    TruthRule truth;
    ToleranceRule tolerance;

    // A quantity with a derivative in the physical parameters (a count or a flag has none).
    constexpr bool has_derivative() const { return kind != MetricKind::count && kind != MetricKind::flag; }
    constexpr bool judged_by_truth() const { return truth != TruthRule::none; }
    constexpr bool machine_cost() const { return kind == MetricKind::cpu_time; }
};

inline constexpr std::array<MetricFamily, 19> kMetricFamilies = {{
    {MetricFamilyId::rest_sag, "rest_sag", Stage::rest, MetricKind::length, false, PhaseKind::none, TruthRule::none,
     ToleranceRule::relative},
    {MetricFamilyId::loaded_sag, "loaded_sag", Stage::loaded, MetricKind::length, false, PhaseKind::none,
     TruthRule::none, ToleranceRule::relative},
    {MetricFamilyId::ball_rest_z, "ball_rest_z", Stage::loaded, MetricKind::length, false, PhaseKind::none,
     TruthRule::none, ToleranceRule::relative},
    {MetricFamilyId::refused, "refused", Stage::start, MetricKind::flag, false, PhaseKind::none, TruthRule::none,
     ToleranceRule::equal},
    {MetricFamilyId::apex, "apex", Stage::dynamic, MetricKind::length, true, PhaseKind::flight, TruthRule::ladder,
     ToleranceRule::relative},
    {MetricFamilyId::contact_duration, "contact_duration", Stage::dynamic, MetricKind::duration, true,
     PhaseKind::contact, TruthRule::ladder, ToleranceRule::relative},
    {MetricFamilyId::touch, "touch", Stage::dynamic, MetricKind::count, true, PhaseKind::contact,
     TruthRule::touch_sequence, ToleranceRule::equal},
    {MetricFamilyId::max_energy_gain, "max_energy_gain", Stage::dynamic, MetricKind::ratio, false, PhaseKind::none,
     TruthRule::run_maximum, ToleranceRule::absolute},
    {MetricFamilyId::passed_through, "passed_through", Stage::dynamic, MetricKind::flag, false, PhaseKind::none,
     TruthRule::whole_run, ToleranceRule::equal},
    {MetricFamilyId::max_contacts, "max_contacts", Stage::dynamic, MetricKind::count, false, PhaseKind::none,
     TruthRule::none, ToleranceRule::equal},
    {MetricFamilyId::steps, "steps", Stage::dynamic, MetricKind::count, false, PhaseKind::none, TruthRule::none,
     ToleranceRule::equal},
    {MetricFamilyId::steps_taken, "steps_taken", Stage::dynamic, MetricKind::count, false, PhaseKind::none,
     TruthRule::none, ToleranceRule::equal},
    {MetricFamilyId::force_evaluations, "force_evaluations", Stage::dynamic, MetricKind::count, false, PhaseKind::none,
     TruthRule::none, ToleranceRule::equal},
    {MetricFamilyId::cpu_seconds, "cpu_seconds", Stage::dynamic, MetricKind::cpu_time, false, PhaseKind::none,
     TruthRule::none, ToleranceRule::relative},
    {MetricFamilyId::observe_seconds, "observe_seconds", Stage::dynamic, MetricKind::cpu_time, false, PhaseKind::none,
     TruthRule::none, ToleranceRule::relative},
    // A free net's motion (docs/metrics.md): smooth, without contact or events, judged by the ladder
    // like an apex but of no phase; a displacement passes through 0 as the net swings, so it is
    // judged in metres.
    {MetricFamilyId::probe_w, "probe_w", Stage::dynamic, MetricKind::length, true, PhaseKind::none, TruthRule::ladder,
     ToleranceRule::absolute},
    {MetricFamilyId::probe_w_end, "probe_w_end", Stage::dynamic, MetricKind::length, false, PhaseKind::none,
     TruthRule::ladder, ToleranceRule::absolute},
    {MetricFamilyId::net_energy_end, "net_energy_end", Stage::dynamic, MetricKind::energy, false, PhaseKind::none,
     TruthRule::ladder, ToleranceRule::relative},
    // The model's observed order of accuracy against modal_exact, checked against a stated figure.
    {MetricFamilyId::observed_order, "observed_order", Stage::order, MetricKind::ratio, false, PhaseKind::none,
     TruthRule::none, ToleranceRule::absolute},
}};

constexpr bool families_follow_their_ids() {
    for (std::size_t i = 0; i < kMetricFamilies.size(); ++i)
        if (static_cast<std::size_t>(kMetricFamilies[i].id) != i) return false;
    return true;
}
static_assert(families_follow_their_ids(), "kMetricFamilies in MetricFamilyId's order");

constexpr const MetricFamily& metric_family(MetricFamilyId id) { return kMetricFamilies[static_cast<std::size_t>(id)]; }

// A metric name parsed: its family and, for an indexed family, its index k ≥ 1 (0 otherwise).
struct MetricName {
    const MetricFamily* family;
    int index;

    constexpr MetricFamilyId id() const { return family->id; }
    constexpr bool is(MetricFamilyId f) const { return family->id == f; }
    // The phase it belongs to (1-based, docs/metrics.md#contact-phases), 0 for none.
    constexpr int phase_number() const {
        switch (family->phase) {
            case PhaseKind::contact:
                return 2 * index - 1;
            case PhaseKind::flight:
                return 2 * index;
            case PhaseKind::none:
                break;
        }
        return 0;
    }
};

// "apex_12" → (apex, 12), "rest_sag" → (rest_sag, 0); nothing for a name no family has: an
// unknown name, an indexed family without its index or with an index of 0, a leading zero or
// more than 9 digits, an unindexed family with one.
constexpr std::optional<MetricName> parse_metric(std::string_view name) {
    for (const MetricFamily& f : kMetricFamilies) {
        if (!f.indexed) {
            if (name == f.name) return MetricName{&f, 0};
            continue;
        }
        if (name.size() < f.name.size() + 2 || name.substr(0, f.name.size()) != f.name || name[f.name.size()] != '_')
            continue;
        const std::string_view digits = name.substr(f.name.size() + 1);
        if (digits.size() > 9 || digits.front() == '0') continue;
        int k = 0;
        for (char c : digits) k = c >= '0' && c <= '9' && k >= 0 ? 10 * k + (c - '0') : -1;
        if (k > 0) return MetricName{&f, k};
    }
    return std::nullopt;
}

// The name of family `id`'s metric k (k ignored for an unindexed family).
inline std::string metric_name(MetricFamilyId id, int k = 0) {
    const MetricFamily& f = metric_family(id);
    return f.indexed ? std::string(f.name) + "_" + std::to_string(k) : std::string(f.name);
}

// The stage that produces `metric`: its family's; `dynamic` for a name no family has, so the run
// that would produce it runs and a check on it is MISSING.
constexpr Stage stage_of(std::string_view metric) {
    const auto m = parse_metric(metric);
    return m ? m->family->stage : Stage::dynamic;
}

// A metric the converged truth judges (docs/metrics.md#converged-truth); false for an unknown name.
constexpr bool is_dynamic_metric(std::string_view metric) {
    const auto m = parse_metric(metric);
    return m && m->family->judged_by_truth();
}

// The CPU-time metrics, which no other run reproduces, so they are never blessed into the baseline.
constexpr bool is_machine_cost(std::string_view metric) {
    const auto m = parse_metric(metric);
    return m && m->family->machine_cost();
}

// Whether `metric` is of family `id`.
constexpr bool is_family(std::string_view metric, MetricFamilyId id) {
    const auto m = parse_metric(metric);
    return m && m->is(id);
}

// The stage's name, as failures.csv and the notes write it.
constexpr std::string_view stage_name(Stage s) {
    switch (s) {
        case Stage::start:
            return "start";
        case Stage::rest:
            return "rest";
        case Stage::loaded:
            return "loaded";
        case Stage::dynamic:
            return "dynamic";
        case Stage::order:
            return "order";
    }
    return "dynamic";
}

// The stage named `name` (failures.csv's `stage` column), or nothing for a word that is no stage.
constexpr std::optional<Stage> parse_stage(std::string_view name) {
    for (Stage s : {Stage::start, Stage::rest, Stage::loaded, Stage::dynamic, Stage::order})
        if (stage_name(s) == name) return s;
    return std::nullopt;
}

}  // namespace tramp
