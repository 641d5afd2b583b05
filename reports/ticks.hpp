// Axis ticks at round numbers. A linear axis steps by 1, 2 or 5 times a power of ten and is
// widened to whole steps, so the first and last ticks are its ends; a log axis runs over whole
// decades, labelled at 10^k (every m-th decade when there are many), with 2…9 × 10^k as minor
// ticks.
#pragma once

#include <string>
#include <vector>

namespace tramp::reports {

struct Ticks {
    double lo = 0, hi = 1;  // the axis range: first and last major tick
    std::vector<double> major;  // labelled, ascending, lo and hi included
    std::vector<double> minor;  // unlabelled (log axes only)
    double step = 1;  // linear: distance between major ticks; log: decades between them
    bool log = false;
};

// The 1-2-5 step closest to `span / target` (span > 0, target ≥ 1).
double nice_step(double span, int target);

// Ticks covering [lo, hi] (either order) with about `target` intervals. A zero-width or
// non-finite range is widened so the axis still has a span.
Ticks linear_ticks(double lo, double hi, int target = 5);

// Decades covering [lo, hi], at most `max_labels` intervals between labelled decades; both ends
// must be > 0 (non-positive or non-finite ends give 1…10).
Ticks log_ticks(double lo, double hi, int max_labels = 8);

// A tick label: the fewest decimals that tell the ticks apart on a linear axis ("0.25", "1500",
// "-2"), 10ⁿ with Unicode superscripts on a log axis.
std::string tick_label(double value, const Ticks& ticks);

}  // namespace tramp::reports
