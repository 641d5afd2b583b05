// Contact and flight phases (docs/metrics.md), the one rule behind contact_duration_k, touch_k,
// apex_k and the report's contact shading: the ball is in contact while at least one node is
// within its radius; a flight shorter than min_flight between two contacts is chatter and joins
// the contact phase around it.
#pragma once

#include <cstddef>
#include <vector>

namespace tramp {

inline constexpr double kMinFlight = 0.05;   // s

// Samples [begin, end): `end` is the first sample of the next phase, or the sample count when the
// phase is still open at the last sample.
struct Phase {
    bool contact = false;
    std::size_t begin = 0, end = 0;
    bool open = false;
};

// Phases from the first contact on, over `count` samples; time(i) in s, in_contact(i) a bool.
template <class TimeOf, class InContact>
std::vector<Phase> contact_phases(std::size_t count, TimeOf time, InContact in_contact,
                                  double min_flight = kMinFlight) {
    std::vector<Phase> raw;
    for (std::size_t i = 0; i < count; ++i) {
        const bool contact = in_contact(i);
        if (raw.empty() && !contact) continue;   // before the first contact
        if (raw.empty() || raw.back().contact != contact) {
            if (!raw.empty()) raw.back().end = i;
            raw.push_back({contact, i, i, false});
        }
    }
    if (raw.empty()) return raw;
    raw.back().end = count;
    raw.back().open = true;

    auto duration = [&](const Phase& p) { return time(p.end < count ? p.end : count - 1) - time(p.begin); };
    std::vector<Phase> merged;
    for (const Phase& p : raw) {
        // Times are k·dt with round-off: a flight of exactly min_flight must not count as shorter.
        const bool chatter = !p.contact && !p.open && duration(p) < min_flight * (1 - 1e-9);
        if ((p.contact || chatter) && !merged.empty() && merged.back().contact) {
            merged.back().end = p.end;
            merged.back().open = p.open;
            continue;
        }
        merged.push_back(p);
    }
    return merged;
}

}  // namespace tramp
