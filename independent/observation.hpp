// The independent engine's own observation, from docs/metrics.md and not from the shared code
// (core/contact_phases.hpp, runs/metrics.cpp): it is told the located instants at which the
// contact count changes, the located apexes (vz = 0 going down) and the state at every accepted
// step, and makes of them the contact phases with their merging, apex_k, contact_duration_k,
// touch_k, max_energy_gain, passed_through and max_contacts; on a free net it is told the state at
// each instant k·duration/8, and gives probe_w_k, probe_w_end and net_energy_end.
#pragma once

#include "independent/measures.hpp"

#include <string>
#include <vector>

namespace tramp::independent {

// A closed flight shorter than this (s) is chatter and merges with the contacts around it; times
// carry round-off, so "shorter" is below min_flight·(1 − 1e-9) (docs/metrics.md, rule 4).
inline constexpr double kMinFlight = 0.05;

// A free net's probe is read at the instants k·duration/8, k = 1 … kProbeInstants.
inline constexpr int kProbeInstants = 7;
std::vector<double> probe_instants(double duration);  // s, in time order

struct NamedValue {
    std::string name;
    double value;
};

class Observer {
public:
    Observer(const NetLayout& layout, const std::optional<Ball>& ball, double gravity)
        : layout_(layout), ball_(ball), gravity_(gravity), probe_(free_net_probe(layout, ball.has_value())) {}
    // The state at t = 0, the ball at rest as it is held (its velocity is given at release).
    void start(const StateVector& y, const Touching& now);
    // Any instant the integration stands on (a step's end, an event): energy and passage.
    void at(const StateVector& y, const Touching& now);
    // The contact count changed at located instant `t`; `now` holds the contacts from then on.
    void contact_changed(double t, const StateVector& y, const Touching& now);
    // The ball stopped rising at `t`, at height `z` (m), touching no node.
    void apex(double t, double z) { apexes_.push_back({t, z}); }
    // Whether the scene is a free net with a probe, whose state is wanted at probe_instants.
    bool watches_probe() const { return probe_ >= 0; }
    // The state at the next of probe_instants.
    void probe_instant(const StateVector& y) { probe_w_.push_back(probe_w(layout_, probe_, y)); }
    // The metrics of the run that ended at `t` in state `y`.
    std::vector<NamedValue> finish(double t, const StateVector& y) const;

private:
    struct Change {
        double time;
        int count, first_trampoline;
        double ball_z;  // m
    };
    struct Apex {
        double time, z;
    };
    struct Phase {
        bool contact;
        double begin, end;  // s; `end` is the run's end for the open phase
        bool open;
        int touch;  // contact: the lowest trampoline touched at its first instant
        double top;  // flight: the highest ball z (m)
    };
    std::vector<Phase> raw_phases(double end_time, double end_z) const;
    double highest_z(double begin, double end, double z_begin, double z_end) const;
    void add_free_net_metrics(const StateVector& y, std::vector<NamedValue>& metrics) const;

    const NetLayout& layout_;
    std::optional<Ball> ball_;
    double gravity_;
    double initial_energy_ = 0, highest_energy_ = -INFINITY;  // J
    bool passed_through_ = false;
    int most_contacts_ = 0;
    std::vector<Change> changes_;
    std::vector<Apex> apexes_;
    int probe_;  // node index, −1 for none
    std::vector<double> probe_w_;  // m, at the probe instants stood on so far
};

// The phases after merging chatter: each closed flight shorter than min_flight joins the contact
// phases before and after it into one.
template <class Phase>
std::vector<Phase> merge_chatter(const std::vector<Phase>& raw) {
    std::vector<Phase> merged;
    bool joining = false;
    for (const Phase& p : raw) {
        if (!p.contact && !p.open && p.end - p.begin < kMinFlight * (1 - 1e-9) && !merged.empty()) {
            joining = true;
            continue;
        }
        if (joining && p.contact) {
            merged.back().end = p.end;
            merged.back().open = p.open;
            joining = false;
            continue;
        }
        merged.push_back(p);
    }
    return merged;
}

}  // namespace tramp::independent
