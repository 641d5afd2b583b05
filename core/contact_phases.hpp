// Contact and flight phases (docs/metrics.md), the one rule behind contact_duration_k, touch_k,
// apex_k and the report's contact shading: the ball is in contact while at least one node is
// within its radius; a flight shorter than min_flight between two contacts is chatter and joins
// the contact phase around it.
//
// The rule is written once, online (PhaseTracker: one sample at a time, in constant memory, so a
// run of any duration is measured as it goes); contact_phases() over a recorded series feeds it.
#pragma once

#include <cstddef>
#include <vector>

namespace tramp {

inline constexpr double kMinFlight = 0.05;  // s

// Samples [begin, end): `end` is the first sample of the next phase, or the sample count when the
// phase is still open at the last sample.
struct Phase {
    bool contact = false;
    std::size_t begin = 0, end = 0;
    bool open = false;
};

// Fed samples 0, 1, 2, … in order, it says what each sample starts and hands over every phase
// once it is final (merged: a chatter flight and the contact after it join the contact before).
class PhaseTracker {
public:
    enum class Start {
        nothing,  // the sample continues the phase it is in (or comes before the first contact)
        contact_phase,  // the first sample of a new contact phase (the first contact, or one after a real flight)
        flight,  // the first sample of a flight (it may yet turn out chatter and join the contact)
    };

    explicit PhaseTracker(double min_flight = kMinFlight) : min_flight_(min_flight) {}

    // The next sample, at `time` (s). Phases it made final go to `final`: at a contact after a
    // real flight, the contact phase before it and that flight, in order.
    Start add(double time, bool in_contact, std::vector<Phase>& final);
    // The run ended: the phases still pending go to `final`, the last one open.
    void finish(std::vector<Phase>& final);

private:
    // Times are k·dt with round-off: a flight of exactly min_flight must not count as shorter.
    bool is_chatter(double flight_duration) const { return flight_duration < min_flight_ * (1 - 1e-9); }

    double min_flight_;
    std::size_t count_ = 0;  // samples added
    bool started_ = false;  // a first contact was seen
    bool in_contact_ = false;  // the last sample was a contact sample
    Phase contact_{true, 0, 0, false};  // the contact phase in progress, or the last one (pending while in flight)
    std::size_t flight_begin_ = 0;
    double flight_begin_time_ = 0;
};

inline PhaseTracker::Start PhaseTracker::add(double time, bool in_contact, std::vector<Phase>& final) {
    const std::size_t i = count_++;
    if (!started_) {
        if (!in_contact) return Start::nothing;  // before the first contact
        started_ = in_contact_ = true;
        contact_.begin = i;
        return Start::contact_phase;
    }
    if (in_contact == in_contact_) return Start::nothing;
    in_contact_ = in_contact;
    if (!in_contact) {
        flight_begin_ = i;
        flight_begin_time_ = time;
        return Start::flight;
    }
    // Back in contact: the flight [flight_begin_, i) is closed with its duration known.
    if (is_chatter(time - flight_begin_time_)) return Start::nothing;  // it joins the contact phase
    contact_.end = flight_begin_;
    final.push_back(contact_);
    final.push_back({false, flight_begin_, i, false});
    contact_ = {true, i, 0, false};
    return Start::contact_phase;
}

inline void PhaseTracker::finish(std::vector<Phase>& final) {
    if (!started_) return;
    if (in_contact_) {
        final.push_back({true, contact_.begin, count_, true});
        return;
    }
    // An open flight is never merged: the contact phase before it closed where it began.
    contact_.end = flight_begin_;
    final.push_back(contact_);
    final.push_back({false, flight_begin_, count_, true});
}

// Phases from the first contact on, over `count` samples; time(i) in s, in_contact(i) a bool.
template <class TimeOf, class InContact>
std::vector<Phase> contact_phases(std::size_t count, TimeOf time, InContact in_contact,
                                  double min_flight = kMinFlight) {
    std::vector<Phase> phases;
    PhaseTracker tracker(min_flight);
    for (std::size_t i = 0; i < count; ++i) tracker.add(time(i), in_contact(i), phases);
    tracker.finish(phases);
    return phases;
}

}  // namespace tramp
