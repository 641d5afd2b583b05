#include "core/metric_families.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace tramp {
namespace {

TEST(MetricFamilies, ParsesIndexedAndPlainNames) {
    const auto apex = parse_metric("apex_12");
    ASSERT_TRUE(apex);
    EXPECT_TRUE(apex->is(MetricFamilyId::apex));
    EXPECT_EQ(apex->index, 12);
    const auto sag = parse_metric("rest_sag");
    ASSERT_TRUE(sag);
    EXPECT_TRUE(sag->is(MetricFamilyId::rest_sag));
    EXPECT_EQ(sag->index, 0);
    const auto duration = parse_metric("contact_duration_3");
    ASSERT_TRUE(duration);
    EXPECT_TRUE(duration->is(MetricFamilyId::contact_duration));
    EXPECT_EQ(duration->index, 3);
}

TEST(MetricFamilies, RefusesWhatNoFamilyHas) {
    // Each of these is a name no engine writes: a check on it must find no value (MISSING), so the
    // parse must not guess a family for it.
    for (const char* name : {"", "apex", "apex_", "apex_0", "apex_01", "apex_1x", "apex_1234567890", "rest_sag_1",
                             "Apex_1", "touch_-1", "max_energy", "contact_duration", "unknown_metric"})
        EXPECT_FALSE(parse_metric(name)) << name;
}

TEST(MetricFamilies, NameRoundTripsThroughParse) {
    for (const MetricFamily& f : kMetricFamilies) {
        const std::string name = metric_name(f.id, 7);
        const auto parsed = parse_metric(name);
        ASSERT_TRUE(parsed) << name;
        EXPECT_EQ(parsed->id(), f.id);
        EXPECT_EQ(parsed->index, f.indexed ? 7 : 0);
    }
}

TEST(MetricFamilies, PhaseNumbersAlternateFromTheFirstContact) {
    // docs/metrics.md#contact-phases: contact k is phase 2k − 1, flight k phase 2k.
    EXPECT_EQ(parse_metric("touch_1")->phase_number(), 1);
    EXPECT_EQ(parse_metric("contact_duration_2")->phase_number(), 3);
    EXPECT_EQ(parse_metric("apex_1")->phase_number(), 2);
    EXPECT_EQ(parse_metric("apex_3")->phase_number(), 6);
    EXPECT_EQ(parse_metric("max_energy_gain")->phase_number(), 0);
}

TEST(MetricFamilies, StagesAndTruthAsDocumented) {
    EXPECT_EQ(stage_of("rest_sag"), Stage::rest);
    EXPECT_EQ(stage_of("loaded_sag"), Stage::loaded);
    EXPECT_EQ(stage_of("ball_rest_z"), Stage::loaded);
    EXPECT_EQ(stage_of("refused"), Stage::start);
    EXPECT_EQ(stage_of("apex_2"), Stage::dynamic);
    EXPECT_EQ(stage_of("observed_order"), Stage::order);
    EXPECT_EQ(stage_of("no_such_metric"), Stage::dynamic);  // runs the run that would make it: MISSING
    std::set<std::string> judged;
    for (const MetricFamily& f : kMetricFamilies)
        if (f.judged_by_truth()) judged.insert(std::string(f.name));
    EXPECT_EQ(judged,
              (std::set<std::string>{"apex", "contact_duration", "touch", "max_energy_gain", "passed_through",
                                     "probe_w", "probe_w_end", "net_energy_end"}));
    EXPECT_TRUE(is_machine_cost("cpu_seconds"));
    EXPECT_TRUE(is_machine_cost("observe_seconds"));
    EXPECT_FALSE(is_machine_cost("steps"));
}

TEST(MetricFamilies, OnlyCountsAndFlagsHaveNoDerivative) {
    for (const char* name : {"touch_1", "passed_through", "steps", "max_contacts", "refused"})
        EXPECT_FALSE(parse_metric(name)->family->has_derivative()) << name;
    for (const char* name : {"apex_1", "contact_duration_1", "max_energy_gain", "rest_sag", "ball_rest_z"})
        EXPECT_TRUE(parse_metric(name)->family->has_derivative()) << name;
}

TEST(MetricFamilies, StageNamesRoundTrip) {
    for (Stage s : {Stage::start, Stage::rest, Stage::loaded, Stage::dynamic, Stage::order})
        EXPECT_EQ(parse_stage(stage_name(s)), s);
    EXPECT_FALSE(parse_stage("warmup"));
}

}  // namespace
}  // namespace tramp
