// Worker threads kept for the two-step pass (row_sweep.hpp), with waits that spin briefly and
// then sleep. OpenMP's waits spin for milliseconds: on a machine shared with other work, a
// thread spinning at a barrier takes the core the thread it waits for needs, and on this 2-core
// machine a pass on two threads then ran at 0.3× one thread's speed (tramp bench, load 3). A wait
// that sleeps after ~30 µs leaves the core to whoever can use it; on a quiet machine the next
// pass or barrier comes well within the spin.
#pragma once

#include <atomic>
#include <functional>
#include <thread>
#include <vector>

namespace tramp {

class ThreadTeam {
public:
    ThreadTeam() = default;
    ThreadTeam(const ThreadTeam&) = delete;
    ThreadTeam& operator=(const ThreadTeam&) = delete;
    ~ThreadTeam();
    // body(thread) on `threads` threads, thread 0 the caller's; returns when every one is done.
    void run(int threads, const std::function<void(int)>& body);
    // Within run's body: returns once every thread of the team has reached it.
    void barrier();

private:
    void resize(int threads);
    void work(int thread, unsigned runs_seen);

    std::vector<std::thread> workers_;  // threads 1 … size − 1
    int size_ = 1;
    const std::function<void(int)>* body_ = nullptr;
    std::atomic<unsigned> start_{0};  // counts runs; a change starts the workers
    std::atomic<unsigned> barrier_generation_{0};
    std::atomic<int> arrived_{0};
    std::atomic<bool> stop_{false};
};

}  // namespace tramp
