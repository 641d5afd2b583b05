// The bracket of a contact crossing that contact_events and adaptive narrow: regula falsi on a
// node's gap |X − C| − R with the Illinois halving (the end that stayed twice in a row has its gap
// halved, so the secant does not stall on one side), the upper end always on the changed side.
#pragma once

#include <algorithm>

namespace tramp {

struct CrossingBracket {
    double lo, hi;  // s or a fraction of a step: `lo` on the side the step started, `hi` past the crossing
    double gap_lo, gap_hi;  // m
    int kept = 0;  // which end stayed last: −1 lower, +1 upper

    // The next probe: the secant's root, kept within the inner 98% of the bracket.
    double probe() const { return lo + (hi - lo) * std::clamp(gap_lo / (gap_lo - gap_hi), 0.01, 0.99); }
    // The probe at `at` with gap `gap` lies past the crossing (`changed`) or before it.
    void narrow(double at, double gap, bool changed) {
        if (changed) {
            hi = at, gap_hi = gap;
            if (kept == -1) gap_lo *= 0.5;
            kept = -1;
        } else {
            lo = at, gap_lo = gap;
            if (kept == 1) gap_hi *= 0.5;
            kept = 1;
        }
    }
};

}  // namespace tramp
