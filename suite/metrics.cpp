#include "suite/metrics.hpp"

#include <algorithm>
#include <cmath>

namespace tramp {

std::optional<double> find_metric(const Metrics& metrics, const std::string& name) {
    for (const auto& m : metrics)
        if (m.name == name) return m.value;
    return std::nullopt;
}

bool is_machine_cost(const std::string& metric) { return metric == "cpu_seconds" || metric == "observe_seconds"; }

std::string stage_of(const std::string& metric) {
    if (metric == "rest_sag") return "rest";
    if (metric == "loaded_sag" || metric == "ball_rest_z") return "loaded";
    if (metric == "refused") return "start";
    return "dynamic";
}

std::vector<Phase> contact_phases(const Trajectory& trajectory, double min_flight) {
    return contact_phases(
        trajectory.size(), [&](std::size_t i) { return trajectory[i].time; },
        [&](std::size_t i) { return trajectory[i].contacts > 0; }, min_flight);
}

Metrics dynamic_metrics(const Trajectory& trajectory, double min_flight) {
    Metrics metrics;
    const std::vector<Phase> phases = contact_phases(trajectory, min_flight);
    int flights = 0, contacts = 0;
    for (const Phase& p : phases) {
        if (p.contact) {
            ++contacts;
            metrics.push_back({"touch_" + std::to_string(contacts), double(trajectory[p.begin].first_trampoline)});
            if (!p.open)
                metrics.push_back({"contact_duration_" + std::to_string(contacts),
                                   trajectory[p.end].time - trajectory[p.begin].time});
            continue;
        }
        // An open flight counts only once the ball is already descending: its apex is behind it.
        if (p.open && !(trajectory.back().velocity.z() < 0)) continue;
        double apex = -INFINITY;
        for (std::size_t i = p.begin; i < p.end; ++i) apex = std::max(apex, trajectory[i].position.z());
        metrics.push_back({"apex_" + std::to_string(++flights), apex});
    }
    if (!trajectory.empty() && trajectory.front().energy != 0) {
        const double initial = trajectory.front().energy;
        double gain = -INFINITY;
        for (const Sample& s : trajectory) gain = std::max(gain, (s.energy - initial) / std::abs(initial));
        metrics.push_back({"max_energy_gain", gain});
    }
    std::stable_sort(metrics.begin(), metrics.end(), [](const Metric& a, const Metric& b) {
        auto family = [](const std::string& n) { return n.substr(0, n.rfind('_')); };
        return family(a.name) < family(b.name);
    });
    return metrics;
}

}  // namespace tramp

namespace tramp {

Metric passage_metric(const Trajectory& trajectory) {
    for (const Sample& s : trajectory)
        if (s.behind_net && s.contacts == 0) return {"passed_through", 1.0};
    return {"passed_through", 0.0};
}

Metric contact_extent_metric(const Trajectory& trajectory) {
    int most = 0;
    for (const Sample& s : trajectory) most = std::max(most, s.contacts);
    return {"max_contacts", static_cast<double>(most)};
}

}  // namespace tramp
