#include "runs/loop_cost.hpp"

#include "runs/cpu_time.hpp"

#include <algorithm>
#include <chrono>

#if defined(__x86_64__) || defined(__i386__)
#include <x86intrin.h>
#endif

namespace tramp {

namespace {

// The time-stamp counter: wall time in ticks of a constant rate (only ratios of it are used).
std::uint64_t ticks() {
#if defined(__x86_64__) || defined(__i386__)
    return __rdtsc();
#else
    return static_cast<std::uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count());
#endif
}

// A sampled step above this many times the loop's mean wall time per step is taken to have been
// interrupted. Legitimate steps vary less: contact_substep's step in contact is up to ~40
// substeps on the seed cases at 2× their dt, against a mean of ~5 over a drop (8×); an
// interruption of the shared machine costs milliseconds, thousands of seed steps.
constexpr double kInterruptedFactor = 16;

}  // namespace

void LoopCost::start() {
    // What a read adds to an interval: the least of a few back-to-back pairs.
    std::uint64_t read_cost = ~std::uint64_t{0};
    for (int i = 0; i < 32; ++i) {
        const std::uint64_t a = ticks();
        const std::uint64_t b = ticks();
        read_cost = std::min(read_cost, b - a);
    }
    *this = LoopCost{};
    read_cost_ = read_cost;
    cpu_start_ = thread_cpu_seconds();
    loop_start_ticks_ = ticks();
}

void LoopCost::close_sample() {
    if (!sampling_) return;
    sampling_ = false;
    const double step_total = static_cast<double>(step_ticks_[0] + step_ticks_[1] + step_ticks_[2]);
    const double mean_step =
        static_cast<double>(mark_ - loop_start_ticks_ - paused_ticks_) / static_cast<double>(step_);
    if (step_total > kInterruptedFactor * mean_step) return;
    for (std::size_t p = 0; p < ticks_.size(); ++p) ticks_[p] += static_cast<double>(step_ticks_[p]);
    ++samples_;
}

void LoopCost::begin_step(long k) {
    close_sample();
    step_ = k;
    sampling_ = (k - 1) % kSampleStride == 0;
    if (!sampling_) return;
    step_ticks_ = {};
    mark_ = ticks();
}

void LoopCost::end_part(LoopPart part) {
    if (!sampling_) return;
    const std::uint64_t now = ticks();
    const std::uint64_t spent = now - mark_;
    step_ticks_[static_cast<std::size_t>(part)] += spent > read_cost_ ? spent - read_cost_ : 0;
    mark_ = now;
}

void LoopCost::pause() {
    cpu_total_ += thread_cpu_seconds() - cpu_start_;
    paused_at_ = ticks();
}

void LoopCost::resume() {
    const std::uint64_t now = ticks();
    paused_ticks_ += now - paused_at_;
    if (sampling_) mark_ = now;  // the paused interval belongs to no part
    cpu_start_ = thread_cpu_seconds();
}

void LoopCost::stop() {
    close_sample();
    cpu_total_ += thread_cpu_seconds() - cpu_start_;
}

double LoopCost::seconds(LoopPart part) const {
    const double all = ticks_[0] + ticks_[1] + ticks_[2];
    if (!(all > 0)) return part == LoopPart::integration ? cpu_total_ : 0.0;  // nothing measurable: all stepping
    return cpu_total_ * ticks_[static_cast<std::size_t>(part)] / all;
}

}  // namespace tramp
