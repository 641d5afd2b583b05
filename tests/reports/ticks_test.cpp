// Axis ticks: round numbers (1, 2 or 5 times a power of ten), even spacing, and a range that
// covers the data, on linear and log axes.
#include "reports/ticks.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace tramp::reports {
namespace {

bool is_one_two_five(double step) {
    const double mantissa = step / std::pow(10.0, std::floor(std::log10(step) + 1e-12));
    return std::abs(mantissa - 1) < 1e-9 || std::abs(mantissa - 2) < 1e-9 || std::abs(mantissa - 5) < 1e-9;
}

::testing::AssertionResult good_linear(double lo, double hi, int target = 5) {
    const Ticks t = linear_ticks(lo, hi, target);
    if (!is_one_two_five(t.step)) return ::testing::AssertionFailure() << "step " << t.step << " is not 1-2-5";
    if (t.major.size() < 2) return ::testing::AssertionFailure() << "fewer than two ticks";
    if (t.major.front() > std::min(lo, hi) || t.major.back() < std::max(lo, hi))
        return ::testing::AssertionFailure()
            << "ticks " << t.major.front() << "…" << t.major.back() << " miss [" << lo << ", " << hi << "]";
    if (t.lo != t.major.front() || t.hi != t.major.back())
        return ::testing::AssertionFailure() << "range is not the end ticks";
    for (std::size_t i = 0; i < t.major.size(); ++i) {
        const double multiple = t.major[i] / t.step;
        if (std::abs(multiple - std::round(multiple)) > 1e-6)
            return ::testing::AssertionFailure() << t.major[i] << " is not a multiple of " << t.step;
        if (i > 0 && std::abs(t.major[i] - t.major[i - 1] - t.step) > 1e-9 * t.step * std::max(1.0, std::abs(multiple)))
            return ::testing::AssertionFailure() << "uneven spacing at " << t.major[i];
    }
    // About `target` intervals: never so few the axis is unreadable, never a crowd.
    const double intervals = static_cast<double>(t.major.size() - 1);
    if (intervals < target / 2.5 || intervals > target * 2.5 + 2)
        return ::testing::AssertionFailure() << intervals << " intervals for target " << target;
    return ::testing::AssertionSuccess();
}

TEST(LinearTicks, KnownRanges) {
    const Ticks t = linear_ticks(0, 3);
    EXPECT_DOUBLE_EQ(t.step, 0.5);
    EXPECT_EQ(t.major, (std::vector<double>{0, 0.5, 1, 1.5, 2, 2.5, 3}));
    const Ticks z = linear_ticks(-0.0137, 0.0049);
    EXPECT_DOUBLE_EQ(z.step, 0.005);
    EXPECT_DOUBLE_EQ(z.lo, -0.015);
    EXPECT_DOUBLE_EQ(z.hi, 0.005);
    // A bound that is already round gains no empty step.
    EXPECT_DOUBLE_EQ(linear_ticks(0, 10).hi, 10);
    EXPECT_DOUBLE_EQ(linear_ticks(0, 10).lo, 0);
}

TEST(LinearTicks, RoundCoveringAndEvenOverManyRanges) {
    std::mt19937 random(12345);
    std::uniform_real_distribution<double> exponent(-8, 8), unit(-1, 1);
    for (int i = 0; i < 2000; ++i) {
        const double scale = std::pow(10.0, exponent(random));
        const double a = unit(random) * scale, b = unit(random) * scale;
        ASSERT_TRUE(good_linear(a, b)) << "range " << a << " " << b;
    }
    EXPECT_TRUE(good_linear(1e6 + 1, 1e6 + 3));  // far from zero
    EXPECT_TRUE(good_linear(-200, -3));  // all negative
    EXPECT_TRUE(good_linear(5, 1));  // reversed
    EXPECT_TRUE(good_linear(0, 8, 8));
}

TEST(LinearTicks, DegenerateRangesStillGetASpan) {
    EXPECT_TRUE(good_linear(5, 5));
    EXPECT_TRUE(good_linear(0, 0));
    const Ticks t = linear_ticks(NAN, 1);
    EXPECT_LT(t.lo, t.hi);
}

TEST(LogTicks, DecadesCoverTheRange) {
    const Ticks t = log_ticks(0.003, 250);
    EXPECT_TRUE(t.log);
    EXPECT_EQ(t.major, (std::vector<double>{1e-3, 1e-2, 1e-1, 1, 10, 100, 1000}));
    EXPECT_DOUBLE_EQ(t.lo, 1e-3);
    EXPECT_DOUBLE_EQ(t.hi, 1e3);
    // 2…9 between each pair of decades.
    EXPECT_EQ(t.minor.size(), 6u * 8);
    EXPECT_DOUBLE_EQ(t.minor.front(), 2e-3);
}

TEST(LogTicks, ManyDecadesAreLabelledSparselyButStillCovered) {
    for (const auto& [lo, hi] :
         std::vector<std::pair<double, double>>{{1e-15, 10}, {3e-300, 1e300}, {0.5, 0.7}, {1, 1}}) {
        const Ticks t = log_ticks(lo, hi);
        EXPECT_LE(t.major.front(), lo * (1 + 1e-12)) << lo;
        EXPECT_GE(t.major.back(), hi * (1 - 1e-12)) << hi;
        EXPECT_GE(t.major.size(), 2u);
        EXPECT_LE(t.major.size(), 9u) << "too many labels for " << lo << "…" << hi;
        for (const double v : t.major) {
            const double k = std::log10(v);
            EXPECT_NEAR(k, std::round(k), 1e-9) << v << " is not a power of ten";
        }
    }
}

TEST(LogTicks, NonPositiveInputFallsBackToOneDecade) {
    const Ticks t = log_ticks(0, -5);
    EXPECT_EQ(t.major, (std::vector<double>{1, 10}));
}

TEST(TickLabel, FewestDecimalsOnLinearAndPowersOfTenOnLog) {
    const Ticks t = linear_ticks(0, 3);
    EXPECT_EQ(tick_label(0.5, t), "0.5");
    EXPECT_EQ(tick_label(2, t), "2.0");
    EXPECT_EQ(tick_label(0, t), "0.0");
    EXPECT_EQ(tick_label(-0.0, t), "0.0");
    const Ticks wide = linear_ticks(0, 2000);
    EXPECT_EQ(tick_label(1500, wide), "1500");
    const Ticks log = log_ticks(1e-3, 10);
    EXPECT_EQ(tick_label(1e-3, log), "10⁻³");
    EXPECT_EQ(tick_label(1, log), "1");
    EXPECT_EQ(tick_label(10, log), "10");
    EXPECT_EQ(tick_label(1e12, log_ticks(1e10, 1e12)), "10¹²");
}

TEST(NiceStep, ClosestOneTwoFive) {
    EXPECT_DOUBLE_EQ(nice_step(10, 5), 2);
    EXPECT_DOUBLE_EQ(nice_step(3, 5), 0.5);
    EXPECT_DOUBLE_EQ(nice_step(7e-6, 7), 1e-6);
    EXPECT_DOUBLE_EQ(nice_step(45, 5), 10);
}

}  // namespace
}  // namespace tramp::reports
