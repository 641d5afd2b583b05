// parallel_for (runs/parallel.hpp): every item once, and the first failure rethrown after every
// thread has stopped, with no new items handed out after it.
#include "runs/parallel.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <vector>

namespace tramp {
namespace {

TEST(ParallelFor, RunsEveryItemExactlyOnce) {
    std::vector<std::atomic<int>> runs(100);
    parallel_for(100, 2, [&](int i) { ++runs[i]; });
    for (const auto& r : runs) EXPECT_EQ(r.load(), 1);
}

TEST(ParallelFor, AFailureOnAnyThreadIsRethrown) {
    // How many items the other thread finishes meanwhile depends on the scheduler, so only the
    // rethrow is asserted with two threads.
    EXPECT_THROW(parallel_for(1000, 2,
                              [&](int i) {
                                  if (i == 3) throw std::runtime_error("item 3 failed");
                              }),
                 std::runtime_error);
}

TEST(ParallelFor, AfterAFailureNoNewItemIsHandedOut) {
    // On one thread the hand-out order is fixed: items 0 to 3 start, 3 fails, none after it.
    int started = 0;
    EXPECT_THROW(parallel_for(1000, 1,
                              [&](int i) {
                                  ++started;
                                  if (i == 3) throw std::runtime_error("item 3 failed");
                              }),
                 std::runtime_error);
    EXPECT_EQ(started, 4);
}

TEST(ParallelFor, TheFailureMessageIsTheItemsOwn) {
    try {
        parallel_for(4, 1, [](int i) {
            if (i == 2) throw std::invalid_argument("case c: bad");
        });
        FAIL() << "no exception";
    } catch (const std::invalid_argument& e) {
        EXPECT_STREQ(e.what(), "case c: bad");
    }
}

TEST(ParallelFor, NoItemsRunsNothing) {
    int runs = 0;
    parallel_for(0, 2, [&](int) { ++runs; });
    EXPECT_EQ(runs, 0);
}

}  // namespace
}  // namespace tramp
