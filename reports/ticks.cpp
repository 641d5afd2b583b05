#include "reports/ticks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace tramp::reports {

double nice_step(double span, int target) {
    const double raw = span / std::max(1, target);
    const double decade = std::pow(10.0, std::floor(std::log10(raw)));
    // Pick by the geometric midpoints of 1, 2, 5, 10 so the chosen step is the closest in ratio.
    const double f = raw / decade;
    const double mantissa = f < std::sqrt(2.0) ? 1 : f < std::sqrt(10.0) ? 2 : f < std::sqrt(50.0) ? 5 : 10;
    return mantissa * decade;
}

Ticks linear_ticks(double lo, double hi, int target) {
    if (!std::isfinite(lo) || !std::isfinite(hi)) lo = 0, hi = 1;
    if (lo > hi) std::swap(lo, hi);
    if (hi - lo <= 1e-12 * std::max(std::abs(lo), std::abs(hi))) {
        // A flat series: give it a span of ±10 % of its value (±1 around zero).
        const double pad = lo == 0 ? 1 : std::abs(lo) * 0.1;
        lo -= pad, hi += pad;
    }
    Ticks t;
    t.step = nice_step(hi - lo, target);
    // Integer multiples of the step, computed as i*step so 0.1-steps do not accumulate error;
    // the small slack keeps a bound that is already round from gaining an extra empty step.
    const long first = static_cast<long>(std::floor(lo / t.step + 1e-9));
    const long last = static_cast<long>(std::ceil(hi / t.step - 1e-9));
    for (long i = first; i <= last; ++i) t.major.push_back(i == 0 ? 0.0 : i * t.step);
    t.lo = t.major.front();
    t.hi = t.major.back();
    return t;
}

Ticks log_ticks(double lo, double hi, int max_labels) {
    if (!(lo > 0) || !(hi > 0) || !std::isfinite(lo) || !std::isfinite(hi)) lo = 1, hi = 10;
    if (lo > hi) std::swap(lo, hi);
    int first = static_cast<int>(std::floor(std::log10(lo) + 1e-9));
    int last = static_cast<int>(std::ceil(std::log10(hi) - 1e-9));
    if (last <= first) last = first + 1;
    Ticks t;
    t.log = true;
    // Every m-th decade labelled, with the axis widened to whole multiples of m; widening can add
    // an interval, so m grows until at most `max_labels` intervals remain.
    const int data_first = first, data_last = last;
    int m = std::max(1, (last - first + max_labels - 1) / std::max(1, max_labels));
    for (;; ++m) {
        first = static_cast<int>(std::floor(static_cast<double>(data_first) / m)) * m;
        last = static_cast<int>(std::ceil(static_cast<double>(data_last) / m)) * m;
        if ((last - first) / m <= std::max(1, max_labels)) break;
    }
    t.step = m;
    for (int k = first; k <= last; ++k) {
        const double decade = std::pow(10.0, k);
        if ((k - first) % m == 0)
            t.major.push_back(decade);
        else
            t.minor.push_back(decade);
        if (m == 1 && k < last)
            for (int f = 2; f <= 9; ++f) t.minor.push_back(f * decade);
    }
    std::sort(t.minor.begin(), t.minor.end());
    t.lo = t.major.front();
    t.hi = t.major.back();
    return t;
}

namespace {

std::string superscript(int k) {
    static const char* const digits[] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
    std::string s = k < 0 ? "⁻" : "";
    const std::string plain = std::to_string(std::abs(k));
    for (const char c : plain) s += digits[c - '0'];
    return s;
}

}  // namespace

std::string tick_label(double value, const Ticks& ticks) {
    if (ticks.log) {
        const int k = static_cast<int>(std::lround(std::log10(value)));
        if (k == 0) return "1";
        if (k == 1) return "10";
        return "10" + superscript(k);
    }
    if (value == 0) value = 0;  // no "-0.0"
    char text[48];
    const double magnitude = std::max(std::abs(ticks.lo), std::abs(ticks.hi));
    if (magnitude >= 1e6 || ticks.step < 1e-4) {
        // Far from 1: scientific notation with as many digits as the step needs.
        const int digits = std::max(0, static_cast<int>(std::ceil(std::log10(magnitude / ticks.step) - 1e-9)) - 1);
        std::snprintf(text, sizeof text, "%.*e", std::min(digits, 6), value);
        return text;
    }
    const int decimals = std::max(0, static_cast<int>(std::ceil(-std::log10(ticks.step) - 1e-9)));
    std::snprintf(text, sizeof text, "%.*f", decimals, value);
    return text;
}

}  // namespace tramp::reports
