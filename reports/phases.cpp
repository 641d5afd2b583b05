#include "reports/phases.hpp"

#include <cmath>
#include <limits>

namespace tramp::reports {

std::vector<Interval> contact_runs(const BallSeries& ball) {
    std::vector<Interval> runs;
    const std::size_t n = ball.t.size();
    for (std::size_t i = 0; i < n; ++i) {
        if (ball.contacts[i] <= 0) continue;
        const std::size_t first = i;
        while (i + 1 < n && ball.contacts[i + 1] > 0) ++i;
        runs.push_back({ball.t[first], ball.t[i + 1 < n ? i + 1 : i]});
    }
    return runs;
}

std::vector<Interval> contact_phases(const BallSeries& ball, double min_flight) {
    const std::size_t n = ball.t.size();
    std::vector<Interval> phases;
    for (const Phase& p : tramp::contact_phases(
             n, [&](std::size_t i) { return ball.t[i]; }, [&](std::size_t i) { return ball.contacts[i] > 0; },
             min_flight))
        if (p.contact) phases.push_back({ball.t[p.begin], ball.t[p.end < n ? p.end : n - 1]});
    return phases;
}

namespace {

// Index of the highest sample with begin ≤ t ≤ end, or npos.
std::size_t highest_between(const BallSeries& ball, double begin, double end) {
    std::size_t best = std::string::npos;
    for (std::size_t i = 0; i < ball.t.size(); ++i)
        if (ball.t[i] >= begin && ball.t[i] <= end && (best == std::string::npos || ball.z[i] > ball.z[best])) best = i;
    return best;
}

}  // namespace

std::vector<ApexMark> locate_apexes(const BallSeries& ball, const std::vector<double>& apex_values, double min_flight) {
    std::vector<ApexMark> marks;
    if (ball.empty()) return marks;
    const auto phases = contact_phases(ball, min_flight);
    double after = -std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < apex_values.size(); ++k) {
        const double value = apex_values[k];
        std::size_t at = std::string::npos;
        if (k < phases.size()) {
            const double end = k + 1 < phases.size() ? phases[k + 1].begin : ball.t.back();
            at = highest_between(ball, phases[k].end, end);
        }
        if (at == std::string::npos) {
            double best = std::numeric_limits<double>::infinity();
            for (std::size_t i = 0; i < ball.t.size(); ++i)
                if (ball.t[i] > after && std::abs(ball.z[i] - value) < best) best = std::abs(ball.z[i] - value), at = i;
        }
        if (at == std::string::npos) break;
        after = ball.t[at];
        marks.push_back({static_cast<int>(k) + 1, ball.t[at], value});
    }
    return marks;
}

}  // namespace tramp::reports
