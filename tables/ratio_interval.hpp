// The statistics of `tramp bench --against`: a speed ratio from adjacent pairs of timed runs, its
// 95% interval, the noise floor and the verdict (docs/cli.md, "tramp bench --against").
//
// Each pair is two runs made one right after the other, so a slow spell of a shared machine falls
// on both or on one pair alone: the median of the pair ratios ignores the pairs it spoils, and
// its interval is distribution-free (the order statistics of the pair ratios, by the binomial
// law of how many fall below the true median), so no normal law is assumed of timing noise.
#pragma once

#include <vector>

namespace tramp {

// A ratio of speeds (this binary's node-steps per second over the other's) and its interval.
struct RatioInterval {
    double ratio = 1, low = 1, high = 1;
};

// Fewest pairs that give a 95% interval for the median: with 5, even [min, max] covers it with
// probability 1 − 2·2⁻⁵ = 93.75% only.
inline constexpr int kFewestPairs = 6;

// The 1-based rank k of the order statistics x_(k) ≤ median ≤ x_(count+1−k) that bound the
// median of `count` ratios with at least 95% probability: the largest k with
// 2·P(Binomial(count, ½) ≤ k − 1) ≤ 0.05. Throws std::invalid_argument below kFewestPairs.
int median_interval_rank(int count);

// The median of `values` (the mean of the middle two for an even count); NaN for none.
double median(std::vector<double> values);

// The median of `ratios` and its interval
// [x_(k), x_(count+1−k)], k = median_interval_rank(count). Throws std::invalid_argument for fewer
// than kFewestPairs ratios or for one not finite and positive.
RatioInterval median_ratio_interval(std::vector<double> ratios);

// How far the interval of the same binary against itself reaches from 1: max(1 − low, high − 1),
// at least 0. A true difference smaller than this cannot be told from the noise of the run.
double noise_floor(const RatioInterval& same_binary);

// Below this relative difference a change of speed is not worth a verdict (5%).
inline constexpr double kSmallestSpeedChange = 0.05;

enum class SpeedVerdict { slower, same, faster };
const char* verdict_name(SpeedVerdict verdict);

// With margin m = max(kSmallestSpeedChange, floor): `slower` when high < 1 − m, `faster` when
// low > 1 + m, else `same`.
SpeedVerdict speed_verdict(const RatioInterval& against_other, double floor);

}  // namespace tramp
