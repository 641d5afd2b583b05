// The statistics of tramp bench --against: the median's order-statistic interval, the noise floor
// and the verdict rule, against values computed apart by hand.
#include "tables/ratio_interval.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace tramp {
namespace {

// The ranks of the distribution-free 95% interval of a median, from the binomial tails worked
// out by hand (and the same as the published tables of the sign-test interval):
//   6 pairs:  P(B ≤ 0) = 1/64 = 0.0156, 2·0.0156 ≤ 0.05; P(B ≤ 1) = 7/64, too much   → k = 1
//   10 pairs: P(B ≤ 1) = 11/1024 = 0.0107; P(B ≤ 2) = 56/1024 = 0.0547               → k = 2
//   15 pairs: P(B ≤ 3) = 576/32768 = 0.0176; P(B ≤ 4) = 1941/32768 = 0.0592          → k = 4
//   20 pairs: P(B ≤ 5) = 21700/1048576 = 0.0207; P(B ≤ 6) = 60460/1048576 = 0.0577   → k = 6
//   30 pairs: P(B ≤ 9) = 0.0214; P(B ≤ 10) = 0.0494                                  → k = 10
TEST(RatioInterval, RankIsTheBinomialTailOfTheSignTest) {
    EXPECT_EQ(median_interval_rank(6), 1);
    EXPECT_EQ(median_interval_rank(10), 2);
    EXPECT_EQ(median_interval_rank(15), 4);
    EXPECT_EQ(median_interval_rank(20), 6);
    EXPECT_EQ(median_interval_rank(30), 10);
}

TEST(RatioInterval, TooFewPairsHaveNoInterval) {
    EXPECT_THROW(median_interval_rank(5), std::invalid_argument);
    EXPECT_THROW(median_ratio_interval({1, 1, 1, 1, 1}), std::invalid_argument);
}

TEST(RatioInterval, RefusesRatiosThatAreNoSpeeds) {
    EXPECT_THROW(median_ratio_interval({1, 1, 1, 1, 1, 0}), std::invalid_argument);
    EXPECT_THROW(median_ratio_interval({1, 1, 1, 1, 1, -2}), std::invalid_argument);
    EXPECT_THROW(median_ratio_interval({1, 1, 1, 1, 1, INFINITY}), std::invalid_argument);
}

TEST(RatioInterval, MedianAndOrderStatisticsOfShuffledPairs) {
    // 15 ratios 0.80, 0.81, …, 0.94 in a shuffled order: the median is the 8th (0.87), the
    // interval the 4th and the 12th (0.83, 0.91), whatever order the pairs came in.
    std::vector<double> ratios;
    for (int i = 0; i < 15; ++i) ratios.push_back(0.80 + 0.01 * i);
    std::mt19937 shuffle(7);
    std::shuffle(ratios.begin(), ratios.end(), shuffle);
    const RatioInterval r = median_ratio_interval(ratios);
    EXPECT_DOUBLE_EQ(r.ratio, 0.80 + 0.01 * 7);
    EXPECT_DOUBLE_EQ(r.low, 0.80 + 0.01 * 3);
    EXPECT_DOUBLE_EQ(r.high, 0.80 + 0.01 * 11);
}

TEST(RatioInterval, EvenCountTakesTheMeanOfTheMiddleTwo) {
    // 10 ratios: median (x_5 + x_6)/2, interval [x_2, x_9].
    const RatioInterval r = median_ratio_interval({1.0, 1.9, 1.1, 1.8, 1.2, 1.7, 1.3, 1.6, 1.4, 1.5});
    EXPECT_DOUBLE_EQ(r.ratio, (1.4 + 1.5) / 2);
    EXPECT_DOUBLE_EQ(r.low, 1.1);
    EXPECT_DOUBLE_EQ(r.high, 1.8);
}

TEST(RatioInterval, OneSpoiledPairDoesNotMoveTheInterval) {
    // A busy neighbour halves one run of B (ratio 2) or of A (ratio 0.5): the order statistics
    // x_(4) and x_(12) of 15 pairs do not reach it.
    std::vector<double> ratios(15, 0.85);
    ratios[3] = 2.0;
    ratios[9] = 0.5;
    const RatioInterval r = median_ratio_interval(ratios);
    EXPECT_DOUBLE_EQ(r.ratio, 0.85);
    EXPECT_DOUBLE_EQ(r.low, 0.85);
    EXPECT_DOUBLE_EQ(r.high, 0.85);
}

TEST(NoiseFloor, IsHowFarTheSelfIntervalReachesFromOne) {
    EXPECT_DOUBLE_EQ(noise_floor({1.0, 0.97, 1.01}), 1 - 0.97);
    EXPECT_DOUBLE_EQ(noise_floor({1.01, 1.005, 1.02}), 1.02 - 1);
    EXPECT_DOUBLE_EQ(noise_floor({1.0, 1.0, 1.0}), 0.0);
}

TEST(SpeedVerdict, MarginIsFivePercentOrTheFloor) {
    // Floor below 5%: the margin is 5%, so high must be under 0.95 (low over 1.05).
    EXPECT_EQ(speed_verdict({0.90, 0.88, 0.949}, 0.02), SpeedVerdict::slower);
    EXPECT_EQ(speed_verdict({0.93, 0.90, 0.951}, 0.02), SpeedVerdict::same);
    EXPECT_EQ(speed_verdict({1.10, 1.051, 1.12}, 0.02), SpeedVerdict::faster);
    EXPECT_EQ(speed_verdict({1.07, 1.049, 1.12}, 0.02), SpeedVerdict::same);
    // Floor 8%: 0.93 is within the noise, 0.91 is not.
    EXPECT_EQ(speed_verdict({0.90, 0.88, 0.93}, 0.08), SpeedVerdict::same);
    EXPECT_EQ(speed_verdict({0.89, 0.87, 0.91}, 0.08), SpeedVerdict::slower);
    EXPECT_EQ(speed_verdict({1.12, 1.09, 1.15}, 0.08), SpeedVerdict::faster);
    // An interval that holds 1 is never a verdict.
    EXPECT_EQ(speed_verdict({0.80, 0.50, 1.01}, 0.0), SpeedVerdict::same);
}

TEST(Median, MiddleValueOrMeanOfTheMiddleTwo) {
    EXPECT_EQ(median({3.0, 1.0, 2.0}), 2.0);
    EXPECT_EQ(median({4.0, 1.0, 3.0, 2.0}), 2.5);
    EXPECT_TRUE(std::isnan(median({})));
}

TEST(SpeedVerdict, NamesAreTheCsvWords) {
    EXPECT_STREQ(verdict_name(SpeedVerdict::slower), "slower");
    EXPECT_STREQ(verdict_name(SpeedVerdict::same), "same");
    EXPECT_STREQ(verdict_name(SpeedVerdict::faster), "faster");
}

}  // namespace
}  // namespace tramp
