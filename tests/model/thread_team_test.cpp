// The two-step pass's thread team (model/thread_team.hpp): every thread runs the body once per
// run, a barrier holds each thread until all have reached it, and the team survives many runs
// and a change of size (a lost wake-up or a miscounted barrier hangs or fails these).
#include "model/thread_team.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <vector>

namespace tramp {
namespace {

TEST(ThreadTeam, EveryThreadRunsTheBodyAndBarriersOrderThePhases) {
    ThreadTeam team;
    for (const int threads : {2, 3, 1, 2}) {
        SCOPED_TRACE(threads);
        for (int run = 0; run < 2000; ++run) {
            std::vector<int> first(threads, -1), second(threads, -1);
            std::atomic<int> phase_one_done{0};
            team.run(threads, [&](int thread) {
                first[thread] = run;
                phase_one_done.fetch_add(1);
                team.barrier();
                // After the barrier every thread has finished the first phase.
                second[thread] = phase_one_done.load();
            });
            for (int k = 0; k < threads; ++k) {
                ASSERT_EQ(first[k], run) << "thread " << k;
                ASSERT_EQ(second[k], threads) << "thread " << k;
            }
        }
    }
}

}  // namespace
}  // namespace tramp
