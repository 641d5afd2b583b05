// The one contact-phase rule (core/contact_phases.hpp) that metrics and the report's shading both
// use, and the release rule (core/release.hpp) every engine asks.
#include "core/contact_phases.hpp"

#include "core/release.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace tramp {
namespace {

// Samples at k·dt, in contact where `pattern` has a 1.
std::vector<Phase> phases_of(const std::vector<int>& pattern, double dt, double min_flight) {
    return contact_phases(
        pattern.size(), [&](std::size_t i) { return static_cast<double>(i) * dt; },
        [&](std::size_t i) { return pattern[i] == 1; }, min_flight);
}

std::vector<int> contact_flight_contact(int flight_samples) {
    std::vector<int> p = {0, 0, 1, 1};
    p.insert(p.end(), flight_samples, 0);
    p.insert(p.end(), {1, 1, 0});
    return p;
}

TEST(ContactPhases, StartAtTheFirstContactAndEndOpen) {
    const auto phases = phases_of({0, 0, 1, 1, 0, 0, 0}, 1.0, 0.5);
    ASSERT_EQ(phases.size(), 2u);
    EXPECT_TRUE(phases[0].contact);
    EXPECT_EQ(phases[0].begin, 2u);
    EXPECT_EQ(phases[0].end, 4u);
    EXPECT_FALSE(phases[0].open);
    EXPECT_FALSE(phases[1].contact);
    EXPECT_TRUE(phases[1].open);
    EXPECT_EQ(phases[1].end, 7u);
}

TEST(ContactPhases, AFlightShorterThanMinFlightIsChatter) {
    // The flight lasts from sample 4 to sample 4 + 3 = 7: 3 s < 3.5 s.
    const auto phases = phases_of(contact_flight_contact(3), 1.0, 3.5);
    ASSERT_EQ(phases.size(), 2u);
    EXPECT_TRUE(phases[0].contact);
    EXPECT_EQ(phases[0].end, 9u);  // one phase across the chatter
}

TEST(ContactPhases, AFlightOfExactlyMinFlightInRoundedTimesIsAFlight) {
    // 50 steps of 1e-3 s computed as k·dt: 0.054 − 0.004 is 0.05 only up to round-off, and a
    // flight of min_flight must not be judged chatter because of that.
    const auto phases = phases_of(contact_flight_contact(50), 1e-3, 0.05);
    ASSERT_EQ(phases.size(), 4u);
    EXPECT_FALSE(phases[1].contact);
    EXPECT_TRUE(phases[2].contact);
}

TEST(ContactPhases, NoContactNoPhase) { EXPECT_TRUE(phases_of({0, 0, 0}, 1.0, 0.05).empty()); }

TEST(Release, FreeFromTheStepThatStartsAtTheReleaseTime) {
    const double dt = 1e-3;
    // 0.3 is not k·1e-3 exactly in binary; 300·dt is the step that must release.
    EXPECT_TRUE(ball_free_for_step(300 * dt, 0.3, dt));
    EXPECT_FALSE(ball_free_for_step(299 * dt, 0.3, dt));
    EXPECT_TRUE(ball_free_for_step(0.0, 0.0, dt));
}

}  // namespace
}  // namespace tramp
