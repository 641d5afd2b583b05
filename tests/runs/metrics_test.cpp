// Dynamic metrics (docs/metrics.md) on hand-built trajectories: contact phases, chatter merging, apex_k,
// contact_duration_k, touch_k and max_energy_gain.
#include "runs/metrics.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

namespace {

using tramp::Metrics;
using tramp::Phase;
using tramp::Sample;
using tramp::Trajectory;

constexpr double kDt = 1e-3;
// Sample times are i·dt (as ModelEngine sets them), so a difference of two times carries a
// round-off of a few ulps of 1 (≈1e-16); 1e-12 is far above that and far below one step (1e-3),
// so a duration off by one sample fails.
constexpr double kTimeTolerance = 1e-12;

// Builds a trajectory phase by phase; sample i is at t = i·dt with energy 10 J unless changed.
class Recorder {
public:
    // `count` samples with the ball touching nodes, the first of them on `trampoline`.
    Recorder& contact(int count, int trampoline = 0, double z = 1.5) {
        for (int i = 0; i < count; ++i) add(z, 0.0, 3, trampoline);
        return *this;
    }
    // `count` samples of flight on a parabola with its top `peak` at flight sample `peak_at`
    // (beyond the flight: still rising at its end). vz > 0 before the top, < 0 after it.
    Recorder& flight(int count, double peak, int peak_at) {
        for (int i = 0; i < count; ++i) {
            const double d = i - peak_at;
            add(peak - 1e-4 * d * d, -0.2 * d, 0, -1);
        }
        return *this;
    }
    Trajectory trajectory;

private:
    void add(double z, double vz, int contacts, int trampoline) {
        Sample s;
        s.time = static_cast<double>(trajectory.size()) * kDt;
        s.position = tramp::Vec3(0.25, -0.5, z);
        s.velocity = tramp::Vec3(0.0, 0.0, vz);
        s.contacts = contacts;
        s.first_trampoline = trampoline;
        s.energy = 10.0;
        trajectory.push_back(s);
    }
};

std::set<std::string> names(const Metrics& metrics) {
    std::set<std::string> out;
    for (const auto& m : metrics) out.insert(m.name);
    return out;
}

double metric(const Metrics& metrics, const std::string& name) {
    const auto value = tramp::find_metric(metrics, name);
    EXPECT_TRUE(value.has_value()) << "no metric " << name;
    return value.value_or(-1e300);
}

::testing::AssertionResult phase_is(const Phase& p, bool contact, std::size_t begin, std::size_t end, bool open) {
    if (p.contact == contact && p.begin == begin && p.end == end && p.open == open)
        return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << (p.contact ? "contact" : "flight") << " [" << p.begin << ", " << p.end
                                         << ")" << (p.open ? " open" : "") << ", expected "
                                         << (contact ? "contact" : "flight") << " [" << begin << ", " << end << ")"
                                         << (open ? " open" : "");
}

// Contact [0,100), flight [100,400) with its top 3.25 m, contact [400,480), then a short open
// flight still rising (not counted).
TEST(Metrics, ContactFlightContact) {
    Recorder r;
    r.contact(100, 0).flight(300, 3.25, 150).contact(80, 1).flight(20, 5.0, 100);
    const Trajectory& t = r.trajectory;

    const auto phases = tramp::contact_phases(t);
    ASSERT_EQ(phases.size(), 4u);
    EXPECT_TRUE(phase_is(phases[0], true, 0, 100, false));
    EXPECT_TRUE(phase_is(phases[1], false, 100, 400, false));
    EXPECT_TRUE(phase_is(phases[2], true, 400, 480, false));
    EXPECT_TRUE(phase_is(phases[3], false, 480, 500, true));

    const Metrics m = tramp::dynamic_metrics(t);
    EXPECT_EQ(names(m),
              (std::set<std::string>{"apex_1", "contact_duration_1", "contact_duration_2", "max_energy_gain", "touch_1",
                                     "touch_2"}));
    EXPECT_EQ(metric(m, "apex_1"), 3.25) << "the top sample's z, exactly";
    // A contact phase lasts from its first sample to the first sample of the next phase.
    EXPECT_EQ(metric(m, "contact_duration_1"), t[100].time - t[0].time);
    EXPECT_NEAR(metric(m, "contact_duration_1"), 0.100, kTimeTolerance);
    EXPECT_NEAR(metric(m, "contact_duration_2"), 0.080, kTimeTolerance);
    EXPECT_EQ(metric(m, "touch_1"), 0);
    EXPECT_EQ(metric(m, "touch_2"), 1);
}

// The fall from the release height comes before the first contact: it is no apex.
TEST(Metrics, FlightBeforeFirstContactIsNoApex) {
    Recorder r;
    r.flight(100, 7.0, 0).contact(100, 0);
    const auto phases = tramp::contact_phases(r.trajectory);
    ASSERT_EQ(phases.size(), 1u);
    EXPECT_TRUE(phase_is(phases[0], true, 100, 200, true));
    const Metrics m = tramp::dynamic_metrics(r.trajectory);
    EXPECT_EQ(names(m), (std::set<std::string>{"max_energy_gain", "touch_1"}));
}

// A 0.02 s flight between two contacts is chatter: one contact phase from 0 to 0.22 s. Its top
// (5 m, higher than the real flight's 3 m) must not become apex_1.
TEST(Metrics, ChatterMergesIntoOneContactPhase) {
    Recorder r;
    r.contact(100, 2).flight(20, 5.0, 10).contact(100, 0).flight(300, 3.0, 150).contact(30, 1);
    const Trajectory& t = r.trajectory;

    const auto phases = tramp::contact_phases(t);
    ASSERT_EQ(phases.size(), 3u);
    EXPECT_TRUE(phase_is(phases[0], true, 0, 220, false));
    EXPECT_TRUE(phase_is(phases[1], false, 220, 520, false));
    EXPECT_TRUE(phase_is(phases[2], true, 520, 550, true));

    const Metrics m = tramp::dynamic_metrics(t);
    EXPECT_EQ(metric(m, "apex_1"), 3.0);
    EXPECT_FALSE(tramp::find_metric(m, "apex_2"));
    EXPECT_NEAR(metric(m, "contact_duration_1"), 0.220, kTimeTolerance);
    EXPECT_EQ(metric(m, "touch_1"), 2) << "the merged phase's first sample";
    EXPECT_EQ(metric(m, "touch_2"), 1);
}

// Every flight shorter than min_flight is merged, wherever it falls in the run.
TEST(Metrics, FlightsShorterThanMinFlightAreMerged) {
    for (int length : {1, 2, 25, 49}) {
        for (int lead = 1; lead <= 120; ++lead) {
            Recorder r;
            r.contact(lead).flight(length, 2.0, length / 2).contact(10).flight(200, 4.0, 100);
            const auto phases = tramp::contact_phases(r.trajectory);
            ASSERT_EQ(phases.size(), 2u) << "flight of " << length << " samples after " << lead;
            EXPECT_TRUE(phase_is(phases[0], true, 0, std::size_t(lead + length + 10), false));
        }
    }
}

// Flights longer than min_flight stand on their own.
TEST(Metrics, FlightsLongerThanMinFlightAreNotMerged) {
    for (int length : {51, 60, 100}) {
        for (int lead = 1; lead <= 120; ++lead) {
            Recorder r;
            r.contact(lead).flight(length, 2.0, length / 2).contact(10);
            const auto phases = tramp::contact_phases(r.trajectory);
            ASSERT_EQ(phases.size(), 3u) << "flight of " << length << " samples after " << lead;
            EXPECT_TRUE(phase_is(phases[1], false, std::size_t(lead), std::size_t(lead + length), false));
            EXPECT_EQ(metric(tramp::dynamic_metrics(r.trajectory), "apex_1"), 2.0);
        }
    }
}

// A flight of exactly min_flight (50 steps of 1 ms) is not "shorter than min_flight" (docs/metrics.md), so
// it is a flight phase — wherever it starts. Its length must not depend on the round-off of
// t[end] − t[begin] (e.g. 0.15 − 0.1 = 0.04999999999999999 in doubles).
TEST(Metrics, FlightOfExactlyMinFlightIsNotMerged) {
    std::vector<int> merged_after;
    for (int lead = 1; lead <= 200; ++lead) {
        Recorder r;
        r.contact(lead).flight(50, 2.0, 25).contact(10);
        if (tramp::contact_phases(r.trajectory).size() != 3u) merged_after.push_back(lead);
    }
    std::string list;
    for (int lead : merged_after) {
        list += ' ';
        list += std::to_string(lead);
    }
    EXPECT_TRUE(merged_after.empty()) << "a 50-step flight was merged as chatter when it started at sample:" << list;
}

TEST(Metrics, OpenFlightCountsWhenDescending) {
    Recorder r;
    r.contact(100).flight(300, 4.0, 150);  // top at flight sample 150, falling at the end
    ASSERT_LT(r.trajectory.back().velocity.z(), 0);
    const auto phases = tramp::contact_phases(r.trajectory);
    ASSERT_EQ(phases.size(), 2u);
    EXPECT_TRUE(phase_is(phases[1], false, 100, 400, true));
    const Metrics m = tramp::dynamic_metrics(r.trajectory);
    EXPECT_EQ(metric(m, "apex_1"), 4.0);
    EXPECT_NEAR(metric(m, "contact_duration_1"), 0.100, kTimeTolerance);
}

TEST(Metrics, OpenFlightDoesNotCountWhileRising) {
    Recorder r;
    r.contact(100).flight(100, 4.0, 200);  // top not reached: still rising at the end
    ASSERT_GT(r.trajectory.back().velocity.z(), 0);
    const auto phases = tramp::contact_phases(r.trajectory);
    ASSERT_EQ(phases.size(), 2u);
    EXPECT_TRUE(phase_is(phases[1], false, 100, 200, true));
    const Metrics m = tramp::dynamic_metrics(r.trajectory);
    EXPECT_FALSE(tramp::find_metric(m, "apex_1")) << "its apex is still ahead";
    EXPECT_TRUE(tramp::find_metric(m, "contact_duration_1"));
}

// The run ends in contact: touch_2 is known, contact_duration_2 is not.
TEST(Metrics, OpenContactHasTouchButNoDuration) {
    Recorder r;
    r.contact(100, 0).flight(200, 3.0, 100).contact(50, 1);
    const auto phases = tramp::contact_phases(r.trajectory);
    ASSERT_EQ(phases.size(), 3u);
    EXPECT_TRUE(phase_is(phases[2], true, 300, 350, true));
    const Metrics m = tramp::dynamic_metrics(r.trajectory);
    EXPECT_EQ(names(m),
              (std::set<std::string>{"apex_1", "contact_duration_1", "max_energy_gain", "touch_1", "touch_2"}));
    EXPECT_EQ(metric(m, "touch_2"), 1);
}

// touch_k is the trampoline at the phase's first sample, not the lowest index seen later in it.
TEST(Metrics, TouchIsTheTrampolineAtThePhasesFirstSample) {
    Recorder r;
    r.contact(1, 2).contact(99, 0).flight(200, 3.0, 100).contact(1, 3).contact(49, 1).flight(100, 2.5, 50);
    const Metrics m = tramp::dynamic_metrics(r.trajectory);
    EXPECT_EQ(metric(m, "touch_1"), 2);
    EXPECT_EQ(metric(m, "touch_2"), 3);
    EXPECT_NEAR(metric(m, "contact_duration_2"), 0.050, kTimeTolerance);
    EXPECT_EQ(metric(m, "apex_2"), 2.5);
}

TEST(Metrics, NoContactGivesNoPhaseMetrics) {
    Recorder r;
    r.flight(500, 7.0, 0);
    EXPECT_TRUE(tramp::contact_phases(r.trajectory).empty());
    const Metrics m = tramp::dynamic_metrics(r.trajectory);
    EXPECT_EQ(names(m), std::set<std::string>{"max_energy_gain"});
}

TEST(Metrics, MaxEnergyGainIsTheLargestRelativeRise) {
    Recorder r;
    r.contact(10).flight(10, 3.0, 5);
    Trajectory t = r.trajectory;
    // Chosen so every ratio is exact in binary: (12.5 − 10)/10 = 0.25.
    t[3].energy = 11.0;
    t[7].energy = 12.5;
    t[12].energy = 9.0;
    t.back().energy = 10.5;
    EXPECT_EQ(metric(tramp::dynamic_metrics(t), "max_energy_gain"), 0.25);

    // A negative E(0) (gravitational energy below the origin): relative to |E(0)|, so a rise from
    // −4 J to −3 J is a gain of +0.25, not −0.25.
    for (auto& s : t) s.energy = -4.5;
    t.front().energy = -4.0;
    t[9].energy = -3.0;
    EXPECT_EQ(metric(tramp::dynamic_metrics(t), "max_energy_gain"), 0.25);

    // Energy only ever falls (a damped run): no gain, the maximum is E(0) itself.
    for (std::size_t i = 0; i < t.size(); ++i) t[i].energy = 10.0 - 0.1 * static_cast<double>(i);
    EXPECT_EQ(metric(tramp::dynamic_metrics(t), "max_energy_gain"), 0.0);
}

}  // namespace

// An engine that located where inside a step the contact began or ended (contact_events) puts the
// phase boundary there; the other samples keep their own times.
TEST(Metrics, ALocatedContactChangeIsThePhaseBoundary) {
    Recorder r;
    r.flight(50, 1.0, 25).contact(100, 0).flight(300, 3.25, 150).contact(80, 0).flight(20, 5.0, 100);
    Trajectory t = r.trajectory;
    const double dt = t[1].time - t[0].time;
    t[50].contact_change_time = t[50].time - 0.3 * dt;  // the first contact began 0.3 dt before its sample
    t[150].contact_change_time = t[150].time - 0.6 * dt;  // and ended 0.6 dt before the flight's first
    const Metrics m = tramp::dynamic_metrics(t);
    EXPECT_EQ(metric(m, "contact_duration_1"), t[150].contact_change_time - t[50].contact_change_time);
    EXPECT_EQ(metric(m, "contact_duration_2"), t[530].time - t[450].time);  // nothing located: the samples
}

namespace {

// A free net's samples: t = i·dt, the probe at `w(t)`, energy 5 J then 6 J at the last sample.
Trajectory free_net_samples(long count, double (*w)(double)) {
    Trajectory t;
    for (long i = 0; i < count; ++i) {
        Sample s;
        s.time = static_cast<double>(i) * kDt;
        s.probe_w = w(s.time);
        s.energy = i + 1 == count ? 6.0 : 5.0;
        t.push_back(s);
    }
    return t;
}

double linear_in_time(double time) { return -2.0 * time; }

TEST(NetMetrics, TheProbeIsTakenAtEachEighthOfTheRunAndAtItsEnd) {
    // 0.4 s at 1 ms: instants every 0.05 s, the samples 50, 100, …, 350; the end at sample 400.
    const Metrics m = tramp::dynamic_metrics(free_net_samples(401, linear_in_time), tramp::kMinFlight, 0.4);
    for (int k = 1; k <= 7; ++k) {
        const auto w = tramp::find_metric(m, "probe_w_" + std::to_string(k));
        ASSERT_TRUE(w) << k;
        EXPECT_NEAR(*w, -2.0 * 0.05 * k, 1e-15) << "the sample at the instant, not a neighbour";
    }
    EXPECT_FALSE(tramp::find_metric(m, "probe_w_8")) << "the end is probe_w_end";
    EXPECT_NEAR(*tramp::find_metric(m, "probe_w_end"), -0.8, 1e-15);
    EXPECT_EQ(*tramp::find_metric(m, "net_energy_end"), 6.0);
}

TEST(NetMetrics, AnInstantOffTheSampleGridIsNotTaken) {
    // 0.4003 s: the eighths fall between samples, so no probe_w_k is made of a neighbour.
    const Metrics m = tramp::dynamic_metrics(free_net_samples(401, linear_in_time), tramp::kMinFlight, 0.4003);
    for (int k = 1; k <= 7; ++k) EXPECT_FALSE(tramp::find_metric(m, "probe_w_" + std::to_string(k))) << k;
    EXPECT_TRUE(tramp::find_metric(m, "probe_w_end"));
}

TEST(NetMetrics, ARunWithoutAProbeHasNoNetMetrics) {
    Trajectory t = free_net_samples(100, linear_in_time);
    for (Sample& s : t) s.probe_w = NAN;  // a ball, or a net too small for an off-axis node
    const Metrics m = tramp::dynamic_metrics(t, tramp::kMinFlight, 0.1);
    EXPECT_FALSE(tramp::find_metric(m, "probe_w_end"));
    EXPECT_FALSE(tramp::find_metric(m, "net_energy_end"));
    EXPECT_FALSE(tramp::find_metric(m, "probe_w_1"));
}

}  // namespace
