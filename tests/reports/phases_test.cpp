// Contact phases and apex marks recovered from ball.csv, line thinning, and the summary tables
// shared by the HTML page and the Markdown file.
#include "reports/phases.hpp"

#include "reports/palette.hpp"
#include "reports/plot.hpp"
#include "reports/summary.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>

namespace tramp::reports {
namespace {

// Samples every 1 ms; `contact` says which are in contact.
BallSeries series(int samples, const std::function<bool(double)>& contact, const std::function<double(double)>& z) {
    BallSeries b;
    for (int i = 0; i < samples; ++i) {
        const double t = i * 1e-3;
        b.t.push_back(t);
        b.x.push_back(0);
        b.y.push_back(0);
        b.z.push_back(z(t));
        b.contacts.push_back(contact(t) ? 1 : 0);
    }
    return b;
}

TEST(Phases, ContactRunsAndChatterJoinedIntoPhases) {
    // Contact 0.100–0.150 s, a 10 ms gap (chatter), 0.160–0.200 s, then flight, then 0.600–0.650 s.
    const auto in_contact = [](double t) {
        return (t >= 0.0995 && t < 0.1495) || (t >= 0.1595 && t < 0.1995) || (t >= 0.5995 && t < 0.6495);
    };
    const BallSeries b = series(1000, in_contact, [](double) { return 1.0; });
    const auto runs = contact_runs(b);
    ASSERT_EQ(runs.size(), 3u);
    EXPECT_NEAR(runs[0].begin, 0.100, 1e-9);
    EXPECT_NEAR(runs[0].end, 0.150, 1e-9);  // up to the first sample without contact
    const auto phases = contact_phases(b, 0.05);
    ASSERT_EQ(phases.size(), 2u);
    EXPECT_NEAR(phases[0].begin, 0.100, 1e-9);
    EXPECT_NEAR(phases[0].end, 0.200, 1e-9);
    EXPECT_NEAR(phases[1].begin, 0.600, 1e-9);
}

TEST(Phases, ApexesSitAtTheHighestPointOfEachFlight) {
    // Bounces every 0.5 s: contact at the bottoms (0.25 + 0.5 k), peaks at 0.5 k; the peak at
    // t = 0 comes before the first contact and is no apex.
    const auto z = [](double t) { return 1 + std::sin(2 * std::numbers::pi * (t - 0.375) / 0.5); };
    const auto in_contact = [&](double t) { return z(t) < 0.2; };
    const BallSeries b = series(1600, in_contact, z);
    const auto marks = locate_apexes(b, {1.99, 1.98});
    ASSERT_EQ(marks.size(), 2u);
    EXPECT_EQ(marks[0].k, 1);
    EXPECT_NEAR(marks[0].t, 0.5, 2e-3);  // the first flight after the first contact began
    EXPECT_DOUBLE_EQ(marks[0].z, 1.99);  // drawn at the metric's value
    EXPECT_NEAR(marks[1].t, 1.0, 2e-3);
}

TEST(Phases, ApexBeyondTheRecordedFlightsFallsBackToTheClosestHeight) {
    const BallSeries b = series(
        1000, [](double) { return false; }, [](double t) { return 3 - t; });
    const auto marks = locate_apexes(b, {2.5});
    ASSERT_EQ(marks.size(), 1u);
    EXPECT_NEAR(marks[0].t, 0.5, 1e-9);
    EXPECT_TRUE(locate_apexes(BallSeries{}, {1.0}).empty());
}

TEST(ThinPoints, KeepsExtremesOfEveryPixelColumnInOrder) {
    std::vector<Point> points;
    for (int i = 0; i < 10000; ++i) points.push_back({i * 0.01, std::sin(i * 0.37) + (i == 5003 ? 10 : 0)});
    const auto kept = thin_points(points);
    EXPECT_LE(kept.size(), 2u * 100);
    EXPECT_TRUE(std::is_sorted(kept.begin(), kept.end(), [](const Point& a, const Point& b) { return a.x < b.x; }));
    EXPECT_TRUE(std::any_of(kept.begin(), kept.end(), [](const Point& p) { return p.y > 9; })) << "the spike was lost";
    // The line still spans the first and the last pixel column (its ends move less than a pixel).
    EXPECT_EQ(std::floor(kept.front().x), std::floor(points.front().x));
    EXPECT_EQ(std::floor(kept.back().x), std::floor(points.back().x));
}

TEST(ThinPoints, ExtremesLessThanHalfAPixelApartAreOnePoint) {
    // A slope of 0.3 px per column: each column's lowest and highest point are 0.27 px apart.
    std::vector<Point> points;
    for (int i = 0; i < 1000; ++i) points.push_back({i * 0.1, i * 0.03});
    const auto kept = thin_points(points);
    EXPECT_EQ(kept.size(), 100u) << "one point per column";
    // 0.6 px per column: both extremes stay.
    for (auto& p : points) p.y *= 2;
    EXPECT_EQ(thin_points(points).size(), 200u);
}

RunData sample_data() {
    RunData d;
    d.metrics = {{"c", "bullet", "apex_1", 1.0}, {"c", "model", "apex_10", 0.1},
                 {"c", "model", "apex_2", 0.9},  {"c", "model", "rest_sag", -0.005},
                 {"c", "model", "apex_1", 1.1},  {"c", "exact", "rest_sag", -0.0051},
                 {"other", "model", "apex_1", 5}};
    d.baseline = {{"c", "model", "apex_1", 1.1}};
    std::vector<CheckRow> checks(3);
    checks[0] = {"c", "apex_1", "bullet", "model", 1.0, 1.1, 0.1, 0.2, CheckKind::rel, CheckStatus::pass, ""};
    checks[1] = {"c", "rest_sag", "exact", "model", -0.0051, -0.005, 1e-4, 1e-5, CheckKind::abs, CheckStatus::fail, ""};
    checks[2] = {"c",  "apex_2",       "baseline",           "model", std::nullopt, 0.9, std::nullopt,
                 1e-9, CheckKind::rel, CheckStatus::missing, ""};
    d.checks = checks;
    return d;
}

TEST(Summary, TotalsCountMissingAsFailed) {
    const RunData d = sample_data();
    const CheckTotals t = check_totals(*d.checks);
    EXPECT_EQ(t.passed(), 1);
    EXPECT_EQ(t.failed(), 2);
    EXPECT_EQ(t.missing, 1);
}

TEST(Summary, WorstDiscrepancyIsTheLargestDifferenceOverTolerance) {
    const RunData d = sample_data();
    const CheckRow* worst = worst_check(*d.checks);
    ASSERT_NE(worst, nullptr);
    EXPECT_EQ(worst->id(), "c/rest_sag/exact/model");
    EXPECT_NEAR(*worst->ratio(), 10, 1e-9);
    EXPECT_EQ(worst_check({}), nullptr);
}

TEST(Summary, MetricTableInNaturalOrderWithEnginesModelBulletExact) {
    const MetricTable t = metric_table(sample_data(), "c", true);
    EXPECT_EQ(t.metrics, (std::vector<std::string>{"apex_1", "apex_2", "apex_10", "rest_sag"}));
    EXPECT_EQ(t.columns, (std::vector<std::string>{"model", "bullet", "exact", "baseline model"}));
    EXPECT_EQ(t.value("apex_1", "bullet"), 1.0);
    EXPECT_FALSE(t.value("apex_2", "exact"));
    EXPECT_EQ(metric_table(sample_data(), "c", false).columns.size(), 3u);
}

// Columns in core/engine_names.hpp's order (the dynamic engines, then exact); a name that is not
// an engine comes after those.
TEST(Summary, MetricTableOrdersEnginesAsTheEngineList) {
    RunData d;
    d.metrics = {{"c", "mujoco", "apex_1", 4}, {"c", "exact", "rest_sag", -1}, {"c", "bullet_native", "apex_1", 3},
                 {"c", "bullet", "apex_1", 2}, {"c", "model", "apex_1", 1},    {"c", "other", "apex_1", 5}};
    EXPECT_EQ(metric_table(d, "c", false).columns,
              (std::vector<std::string>{"model", "bullet", "bullet_native", "mujoco", "exact", "other"}));
}

// Every engine keeps one colour everywhere, and no two known engines (nor an unknown one) share it.
TEST(Palette, EveryKnownEngineHasItsOwnColour) {
    const std::vector<std::string> colours = {palette::engine("model"),         palette::engine("bullet"),
                                              palette::engine("bullet_native"), palette::engine("mujoco"),
                                              palette::engine("exact"),         palette::engine("baseline"),
                                              palette::engine("something else")};
    for (std::size_t i = 0; i < colours.size(); ++i)
        for (std::size_t j = i + 1; j < colours.size(); ++j) EXPECT_NE(colours[i], colours[j]) << i << " " << j;
}

TEST(Summary, ApexValuesInOrderUpToTheFirstGap) {
    EXPECT_EQ(apex_values(sample_data(), "c", "model"), (std::vector<double>{1.1, 0.9}));
    EXPECT_TRUE(apex_values(sample_data(), "c", "exact").empty());
}

}  // namespace
}  // namespace tramp::reports
