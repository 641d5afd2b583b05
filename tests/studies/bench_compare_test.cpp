// tramp bench --against's scenes and the row its summary names.
#include "studies/bench_compare.hpp"

#include <gtest/gtest.h>

namespace tramp {
namespace {

TEST(BenchCompare, ScenesAreThoseOfTheModelsBenchmark) {
    // n = 101: contact 0 and 1 on one thread; n = 301: each on 1 and 2 threads.
    const auto scenes = model_bench_scenes({101, 301});
    ASSERT_EQ(scenes.size(), 6u);
    EXPECT_EQ(scenes[0].n, 101);
    EXPECT_EQ(scenes[1].contact, 1);
    EXPECT_EQ(scenes[1].threads, 1);
    int two_threads = 0;
    for (const auto& s : scenes) two_threads += s.threads == 2;
    EXPECT_EQ(two_threads, 2);
}

TEST(BenchCompare, WorstRowIsTheSlowestFoundSlower) {
    // A row too noisy for a verdict may have the lowest ratio; the summary names the slower one.
    const std::vector<BenchCompareRow> rows = {
        {"model", 101, 0, 1, {0.93, 0.91, 0.94}, SpeedVerdict::slower},
        {"model", 101, 1, 1, {0.90, 0.80, 1.02}, SpeedVerdict::same},
        {"model", 301, 0, 1, {0.92, 0.90, 0.93}, SpeedVerdict::slower},
    };
    EXPECT_EQ(&worst_row(rows), &rows[2]);
    const std::vector<BenchCompareRow> none_slower = {
        {"model", 101, 0, 1, {1.01, 0.99, 1.02}, SpeedVerdict::same},
        {"model", 101, 1, 1, {0.98, 0.96, 1.00}, SpeedVerdict::same},
    };
    EXPECT_EQ(&worst_row(none_slower), &none_slower[1]);
}

}  // namespace
}  // namespace tramp
