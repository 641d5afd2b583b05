#include "tables/ratio_interval.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace tramp {

int median_interval_rank(int count) {
    if (count < kFewestPairs)
        throw std::invalid_argument("a 95% interval for a median needs at least " + std::to_string(kFewestPairs) +
                                    " pairs, not " + std::to_string(count));
    // P(B ≤ j) for B ~ Binomial(count, ½), summed term by term: C(count, j)·2^−count, the binomial
    // coefficient grown as C(count, j + 1) = C(count, j)·(count − j)/(j + 1) in doubles (exact
    // enough: the tail is compared with 0.025, not printed).
    const double half_power = std::pow(0.5, count);
    double term = half_power, below = 0;  // term = C(count, j)·2^−count
    int k = 0;
    for (int j = 0; j < count; ++j) {
        below += term;  // P(B ≤ j)
        if (2 * below > 0.05) break;
        k = j + 1;  // [x_(j+1), x_(count−j)] still covers with 1 − 2·P(B ≤ j) ≥ 95%
        term = term * (count - j) / (j + 1);
    }
    return k;
}

double median(std::vector<double> values) {
    if (values.empty()) return NAN;
    std::sort(values.begin(), values.end());
    const std::size_t m = values.size() / 2;
    return values.size() % 2 == 1 ? values[m] : 0.5 * (values[m - 1] + values[m]);
}

RatioInterval median_ratio_interval(std::vector<double> ratios) {
    for (double r : ratios)
        if (!(std::isfinite(r) && r > 0))
            throw std::invalid_argument("a speed ratio must be finite and positive, not " + std::to_string(r));
    const int k = median_interval_rank(static_cast<int>(ratios.size()));
    std::sort(ratios.begin(), ratios.end());
    const std::size_t count = ratios.size();
    return {median(ratios), ratios[static_cast<std::size_t>(k - 1)], ratios[count - static_cast<std::size_t>(k)]};
}

double noise_floor(const RatioInterval& same_binary) {
    return std::max({0.0, 1 - same_binary.low, same_binary.high - 1});
}

const char* verdict_name(SpeedVerdict verdict) {
    switch (verdict) {
        case SpeedVerdict::slower:
            return "slower";
        case SpeedVerdict::faster:
            return "faster";
        case SpeedVerdict::same:
            break;
    }
    return "same";
}

SpeedVerdict speed_verdict(const RatioInterval& against_other, double floor) {
    const double margin = std::max(kSmallestSpeedChange, floor);
    if (against_other.high < 1 - margin) return SpeedVerdict::slower;
    if (against_other.low > 1 + margin) return SpeedVerdict::faster;
    return SpeedVerdict::same;
}

}  // namespace tramp
