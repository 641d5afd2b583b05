#include "independent/observation.hpp"

#include "core/metric_families.hpp"

#include <algorithm>
#include <cmath>

namespace tramp::independent {

std::vector<double> probe_instants(double duration) {
    std::vector<double> instants;
    for (int k = 1; k <= kProbeInstants; ++k) instants.push_back(k * duration / (kProbeInstants + 1));
    return instants;
}

void Observer::start(const StateVector& y, const Touching& now) {
    initial_energy_ = energy(layout_, ball_, gravity_, y);
    highest_energy_ = initial_energy_;
    most_contacts_ = now.count;
    if (now.count > 0) changes_.push_back({0.0, now.count, now.first_trampoline, y[6 * layout_.nodes + 2]});
    at(y, now);
}

void Observer::at(const StateVector& y, const Touching& now) {
    highest_energy_ = std::max(highest_energy_, energy(layout_, ball_, gravity_, y));
    if (ball_ && now.count == 0 && behind_a_net(layout_, y)) passed_through_ = true;
}

void Observer::contact_changed(double t, const StateVector& y, const Touching& now) {
    most_contacts_ = std::max(most_contacts_, now.count);
    changes_.push_back({t, now.count, now.first_trampoline, y[6 * layout_.nodes + 2]});
    at(y, now);
}

double Observer::highest_z(double begin, double end, double z_begin, double z_end) const {
    double top = std::max(z_begin, z_end);
    for (const Apex& a : apexes_)
        if (a.time >= begin && a.time <= end) top = std::max(top, a.z);
    return top;
}

// Maximal runs of contact and of no contact, from the first contact on (the initial fall is no
// flight).
std::vector<Observer::Phase> Observer::raw_phases(double end_time, double end_z) const {
    std::vector<Phase> phases;
    double z_begin = 0;
    for (const Change& c : changes_) {
        const bool contact = c.count > 0;
        if (!phases.empty() && phases.back().contact == contact) {
            if (contact) continue;  // fewer or more nodes, still a contact
        }
        if (phases.empty() && !contact) continue;
        if (!phases.empty()) {
            Phase& previous = phases.back();
            previous.end = c.time;
            previous.open = false;
            if (!previous.contact) previous.top = highest_z(previous.begin, c.time, z_begin, c.ball_z);
        }
        phases.push_back({contact, c.time, end_time, true, c.first_trampoline, 0.0});
        z_begin = c.ball_z;
    }
    if (!phases.empty() && !phases.back().contact)
        phases.back().top = highest_z(phases.back().begin, end_time, z_begin, end_z);
    return phases;
}

std::vector<NamedValue> Observer::finish(double t, const StateVector& y) const {
    std::vector<NamedValue> metrics;
    const double vz_end = y[6 * layout_.nodes + 5];
    int contacts = 0, flights = 0;
    for (const Phase& p : merge_chatter(raw_phases(t, y[6 * layout_.nodes + 2]))) {
        if (p.contact) {
            ++contacts;
            if (!p.open) metrics.push_back({metric_name(MetricFamilyId::contact_duration, contacts), p.end - p.begin});
            metrics.push_back({metric_name(MetricFamilyId::touch, contacts), static_cast<double>(p.touch)});
        } else {
            ++flights;
            if (!p.open || vz_end < 0) metrics.push_back({metric_name(MetricFamilyId::apex, flights), p.top});
        }
    }
    if (initial_energy_ != 0)
        metrics.push_back({metric_name(MetricFamilyId::max_energy_gain),
                           (highest_energy_ - initial_energy_) / std::abs(initial_energy_)});
    if (ball_) {
        metrics.push_back({metric_name(MetricFamilyId::passed_through), passed_through_ ? 1.0 : 0.0});
        metrics.push_back({metric_name(MetricFamilyId::max_contacts), static_cast<double>(most_contacts_)});
    }
    add_free_net_metrics(y, metrics);
    return metrics;
}

// probe_w_k at each instant stood on, probe_w_end and net_energy_end at the run's end `y`.
void Observer::add_free_net_metrics(const StateVector& y, std::vector<NamedValue>& metrics) const {
    if (!watches_probe()) return;
    for (std::size_t k = 0; k < probe_w_.size(); ++k)
        metrics.push_back({metric_name(MetricFamilyId::probe_w, static_cast<int>(k) + 1), probe_w_[k]});
    metrics.push_back({metric_name(MetricFamilyId::probe_w_end), probe_w(layout_, probe_, y)});
    metrics.push_back({metric_name(MetricFamilyId::net_energy_end), energy(layout_, ball_, gravity_, y)});
}

}  // namespace tramp::independent
