#include "runs/metrics.hpp"

#include <algorithm>
#include <cmath>

namespace tramp {

std::optional<double> find_metric(const Metrics& metrics, const std::string& name) {
    for (const auto& m : metrics)
        if (m.name == name) return m.value;
    return std::nullopt;
}

std::vector<Phase> contact_phases(const Trajectory& trajectory, double min_flight) {
    return contact_phases(
        trajectory.size(), [&](std::size_t i) { return trajectory[i].time; },
        [&](std::size_t i) { return trajectory[i].contacts > 0; }, min_flight);
}

void MetricsAccumulator::take(const Phase& p) {
    if (p.contact) {
        ++contacts_;
        phase_metrics_.push_back({metric_name(MetricFamilyId::touch, contacts_), double(touch_)});
        // A closed contact phase ends at the first sample of the real flight after it.
        if (!p.open)
            phase_metrics_.push_back(
                {metric_name(MetricFamilyId::contact_duration, contacts_), flight_begin_time_ - contact_begin_time_});
        return;
    }
    // An open flight counts only once the ball is already descending: its apex is behind it.
    if (p.open && !(last_vz_ < 0)) return;
    phase_metrics_.push_back({metric_name(MetricFamilyId::apex, ++flights_), flight_top_});
}

void MetricsAccumulator::observe_net(const Sample& s) {
    if (std::isnan(s.probe_w)) return;
    last_net_sample_ = s;
    if (!(instant_spacing_ > 0)) return;
    // The instant k·spacing is taken from the sample at it, to round-off of the time (k·dt).
    const long k = std::lround(s.time / instant_spacing_);
    if (k <= instants_taken_ || k >= kNetInstants) return;
    if (std::abs(s.time - static_cast<double>(k) * instant_spacing_) > 1e-9 * instant_spacing_) return;
    instants_taken_ = static_cast<int>(k);
    net_metrics_.push_back({metric_name(MetricFamilyId::probe_w, static_cast<int>(k)), s.probe_w});
}

void MetricsAccumulator::add(const Sample& s) {
    observe_net(s);
    if (!any_sample_) {
        any_sample_ = true;
        initial_energy_ = s.energy;
        energy_gain_ = -INFINITY;
    }
    if (initial_energy_ != 0)
        energy_gain_ = std::max(energy_gain_, (s.energy - initial_energy_) / std::abs(initial_energy_));
    if (s.behind_net && s.contacts == 0) passed_through_ = true;
    most_contacts_ = std::max(most_contacts_, s.contacts);
    last_vz_ = s.velocity.z();

    final_.clear();
    const PhaseTracker::Start start = tracker_.add(s.phase_time(), s.contacts > 0, final_);
    for (const Phase& p : final_) take(p);  // before this sample starts anything: it is not theirs
    switch (start) {
        case PhaseTracker::Start::contact_phase:
            contact_begin_time_ = s.phase_time();
            touch_ = s.first_trampoline;
            break;
        case PhaseTracker::Start::flight:
            flight_begin_time_ = s.phase_time();
            flight_top_ = std::max(-double(INFINITY), s.position.z());  // as a max from −∞: a NaN z stays out
            break;
        case PhaseTracker::Start::nothing:
            flight_top_ = std::max(flight_top_, s.position.z());  // harmless outside a flight: reset at its start
            break;
    }
}

Metrics MetricsAccumulator::finish() {
    final_.clear();
    tracker_.finish(final_);
    for (const Phase& p : final_) take(p);
    Metrics metrics = std::move(phase_metrics_);
    if (any_sample_ && initial_energy_ != 0)
        metrics.push_back({metric_name(MetricFamilyId::max_energy_gain), energy_gain_});
    for (const Metric& m : net_metrics_) metrics.push_back(m);
    if (last_net_sample_) {
        metrics.push_back({metric_name(MetricFamilyId::probe_w_end), last_net_sample_->probe_w});
        metrics.push_back({metric_name(MetricFamilyId::net_energy_end), last_net_sample_->energy});
    }
    // By family name, then in the order they came (k): apex, contact_duration, max_energy_gain,
    // net_energy_end, probe_w, probe_w_end, touch.
    std::stable_sort(metrics.begin(), metrics.end(), [](const Metric& a, const Metric& b) {
        return parse_metric(a.name)->family->name < parse_metric(b.name)->family->name;
    });
    return metrics;
}

namespace {

MetricsAccumulator accumulated(const Trajectory& trajectory, double min_flight = kMinFlight, double duration_s = NAN) {
    MetricsAccumulator a(min_flight, duration_s);
    for (const Sample& s : trajectory) a.add(s);
    return a;
}

}  // namespace

Metrics dynamic_metrics(const Trajectory& trajectory, double min_flight, double duration_s) {
    return accumulated(trajectory, min_flight, duration_s).finish();
}

Metric passage_metric(const Trajectory& trajectory) { return accumulated(trajectory).passage(); }

Metric contact_extent_metric(const Trajectory& trajectory) { return accumulated(trajectory).contact_extent(); }

}  // namespace tramp
