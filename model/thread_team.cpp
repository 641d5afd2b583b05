#include "model/thread_team.hpp"

namespace tramp {

namespace {

// About 30 µs of pause instructions (each tens of cycles): far longer than a quiet machine
// takes between barriers of one pass, far shorter than a scheduler's time slice.
constexpr int kSpins = 2000;

void wait_for_change(const std::atomic<unsigned>& value, unsigned seen) {
    for (int i = 0; i < kSpins; ++i) {
        if (value.load(std::memory_order_acquire) != seen) return;
        __builtin_ia32_pause();
    }
    while (value.load(std::memory_order_acquire) == seen) value.wait(seen, std::memory_order_acquire);
}

}  // namespace

ThreadTeam::~ThreadTeam() { resize(1); }

void ThreadTeam::resize(int threads) {
    if (threads == size_) return;
    if (!workers_.empty()) {
        stop_.store(true, std::memory_order_release);
        start_.fetch_add(1, std::memory_order_release);
        start_.notify_all();
        for (auto& w : workers_) w.join();
        workers_.clear();
        stop_.store(false, std::memory_order_relaxed);
    }
    size_ = threads;
    // The run count now, passed in: a worker that reads it itself could start after the first
    // run was signalled and wait for the one after.
    const unsigned runs = start_.load(std::memory_order_acquire);
    for (int k = 1; k < threads; ++k) workers_.emplace_back([this, k, runs] { work(k, runs); });
}

void ThreadTeam::work(int thread, unsigned seen) {
    for (;;) {
        wait_for_change(start_, seen);
        seen = start_.load(std::memory_order_acquire);
        if (stop_.load(std::memory_order_acquire)) return;
        (*body_)(thread);
        barrier();  // the end of the run
    }
}

void ThreadTeam::run(int threads, const std::function<void(int)>& body) {
    resize(threads);
    if (threads == 1) return body(0);
    body_ = &body;
    start_.fetch_add(1, std::memory_order_release);  // publishes body_
    start_.notify_all();
    body(0);
    barrier();
}

void ThreadTeam::barrier() {
    if (size_ == 1) return;
    const unsigned generation = barrier_generation_.load(std::memory_order_acquire);
    if (arrived_.fetch_add(1, std::memory_order_acq_rel) + 1 == size_) {
        arrived_.store(0, std::memory_order_relaxed);
        barrier_generation_.fetch_add(1, std::memory_order_release);
        barrier_generation_.notify_all();
        return;
    }
    wait_for_change(barrier_generation_, generation);
}

}  // namespace tramp
