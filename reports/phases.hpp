// Contact and flight phases of a ball trajectory as docs/metrics.md defines them, recovered from the
// contacts column of ball.csv, so the height chart can shade contact and put each apex_k from
// metrics.csv where the trajectory reaches it.
#pragma once

#include "core/contact_phases.hpp"
#include "reports/run_data.hpp"

#include <vector>

namespace tramp::reports {

struct Interval {
    double begin = 0, end = 0;  // s
};

// Maximal runs of samples with contacts > 0. A run lasts from its first sample to the next
// sample without contact (or the last sample), so a one-sample contact still has a width.
std::vector<Interval> contact_runs(const BallSeries& ball);

// The contact phases of core/contact_phases.hpp (the rule contact_duration_k is measured by), each
// from its first sample to the first sample of the flight after it.
std::vector<Interval> contact_phases(const BallSeries& ball, double min_flight = kMinFlight);

struct ApexMark {
    int k = 0;  // apex_k
    double t = 0;  // s, where the trajectory peaks in the k-th flight phase
    double z = 0;  // m, the metric's value
};

// One mark per value of apex_1, apex_2, … (in that order): at the highest sample of the k-th
// flight phase after the first contact phase began; when the phases in ball.csv do not reach k
// (the file is thinned, the metric came from every step), at the sample after the previous
// mark whose height is closest to the value.
std::vector<ApexMark> locate_apexes(const BallSeries& ball, const std::vector<double>& apex_values,
                                    double min_flight = kMinFlight);

}  // namespace tramp::reports
