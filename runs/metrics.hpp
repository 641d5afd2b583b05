// Metric definitions of docs/metrics.md, computed from a recorded trajectory or a static solution, so
// every engine is measured by the same code.
#pragma once

#include "core/contact_phases.hpp"
#include "core/metric_families.hpp"
#include "runs/trajectory.hpp"

#include <cmath>
#include <optional>
#include <string>
#include <vector>

namespace tramp {

struct Metric {
    std::string name;
    double value = 0;
};
using Metrics = std::vector<Metric>;

std::optional<double> find_metric(const Metrics& metrics, const std::string& name);

// The instants of a free net's metrics: k·duration/8 for k = 1 … 7 (docs/metrics.md, probe_w_k).
// On every level's grid when duration/8 is a multiple of the coarsest dt, never a sampled extremum.
inline constexpr int kNetInstants = 8;

// The dynamic metrics of docs/metrics.md — apex_k, contact_duration_k, touch_k, max_energy_gain,
// passed_through, max_contacts, and for a free net probe_w_k, probe_w_end, net_energy_end —
// computed online: fed every sample of a run in order, in constant memory (a phase's figures are
// kept only until it is final). This is their one implementation: the functions over a recorded
// trajectory below feed it. `duration_s` places the instants of probe_w_k (none when NaN).
class MetricsAccumulator {
public:
    explicit MetricsAccumulator(double min_flight = kMinFlight, double duration_s = NAN)
        : tracker_(min_flight), instant_spacing_(duration_s / kNetInstants) {}
    void add(const Sample& s);
    // After the last sample, once: apex_k, contact_duration_k, touch_k and max_energy_gain.
    Metrics finish();
    Metric passage() const { return {metric_name(MetricFamilyId::passed_through), passed_through_ ? 1.0 : 0.0}; }
    Metric contact_extent() const {
        return {metric_name(MetricFamilyId::max_contacts), static_cast<double>(most_contacts_)};
    }

private:
    void take(const Phase& p);
    void observe_net(const Sample& s);

    PhaseTracker tracker_;
    std::vector<Phase> final_;  // phases made final by the last sample (at most 2)
    Metrics phase_metrics_;
    int contacts_ = 0, flights_ = 0;
    double contact_begin_time_ = 0, flight_begin_time_ = 0;  // s
    int touch_ = -1;  // first_trampoline at the contact phase's first sample
    double flight_top_ = 0;  // highest z since the flight began (m)
    bool any_sample_ = false;
    double initial_energy_ = 0, energy_gain_ = 0;
    double last_vz_ = 0;
    bool passed_through_ = false;
    int most_contacts_ = 0;
    double instant_spacing_;  // s between the instants of probe_w_k
    int instants_taken_ = 0;
    Metrics net_metrics_;  // probe_w_k as their instants pass
    std::optional<Sample> last_net_sample_;  // the latest sample with a probe: the end's metrics
};

// core/contact_phases.hpp's phases of a recorded trajectory.
std::vector<Phase> contact_phases(const Trajectory& trajectory, double min_flight = kMinFlight);

// apex_k, contact_duration_k, touch_k, max_energy_gain and a free net's metrics (probe_w_k only
// with a finite `duration_s`).
Metrics dynamic_metrics(const Trajectory& trajectory, double min_flight = kMinFlight, double duration_s = NAN);

}  // namespace tramp

namespace tramp {

// `passed_through` (1 or 0) for a run with a ball: at some sample the ball was behind a net
// (Sample::behind_net: below the cell it is over) and touching no node — it went through (a heavy
// ball punching through, a small ball slipping between nodes) rather than being held or thrown
// back. A ball deep in a sagging net stays in front of its cell and does not count.
Metric passage_metric(const Trajectory& trajectory);

// `max_contacts` for a run with a ball: the most nodes in contact at one sample. A contact that
// stays local touches a few nodes around the impact however fine the net (hard_fine).
Metric contact_extent_metric(const Trajectory& trajectory);

}  // namespace tramp
