// What a dynamic run's loop costs, split by what the time went to (docs/metrics.md, cost): the
// integration (every Engine::step(), substeps included: `cpu_seconds`), the observation (the
// per-step observables and metric accumulators: `observe_seconds`) and the recording (ball.csv,
// VTK frames, snapshots, replay frames: counted in neither). `tramp run`, `validate` and `sweep`
// all measure through this one class, so both figures mean the same thing everywhere.
//
// Why sampled: a step of the seed net takes about 0.3 µs, and reading the thread's CPU clock is a
// system call that costs more than that (9 µs measured in this project's containers), so a clock
// read around every step would measure the clock. The loop's thread CPU time is read twice, at
// its start and its end, and split between the parts in the proportion the time-stamp counter
// (a few ns a read) measures inside each part on every kSampleStride-th step. A sampled step
// the scheduler interrupted (the machine is shared) would weigh milliseconds of another process
// into one part, so a sample far above the loop's mean step is left out.
#pragma once

#include <array>
#include <cstdint>

namespace tramp {

enum class LoopPart { integration = 0, observation = 1, recording = 2 };

class LoopCost {
public:
    // 17: coprime with the model's own checks every 16 and 256 steps (model/model_engine.cpp), so
    // the samples fall on every phase of them; about 2 counter reads per 17 steps add ~1% to a
    // seed step.
    static constexpr long kSampleStride = 17;

    // Reads the thread's CPU clock and measures what a counter read itself costs.
    void start();
    // Marks the beginning of step k's loop body (k = 1, 2, …; step 1 is always sampled, so a
    // short run has a split too).
    void begin_step(long k);
    // Ends the part of the loop body that has just run (integration, then observation, then
    // recording; a part may be skipped).
    void end_part(LoopPart part);
    // Recording that writes a file now and then (a VTK frame, a snapshot) runs with the clock
    // paused: it is neither integration nor observation, and too rare for a sample to weigh it.
    void pause();
    void resume();
    // Reads the thread's CPU clock again; seconds() is valid afterwards.
    void stop();

    // The loop's thread CPU time (s) attributed to `part`.
    double seconds(LoopPart part) const;
    // Sampled steps kept for the split (a step the scheduler interrupted is left out).
    long samples() const { return samples_; }

private:
    void close_sample();

    double cpu_start_ = 0, cpu_total_ = 0;
    std::uint64_t loop_start_ticks_ = 0;
    std::uint64_t paused_at_ = 0, paused_ticks_ = 0;
    std::uint64_t read_cost_ = 0;  // ticks one counter read adds to an interval
    bool sampling_ = false;
    long step_ = 0;
    std::uint64_t mark_ = 0;  // counter at the end of the previous part of this step
    std::array<std::uint64_t, 3> step_ticks_{};
    std::array<double, 3> ticks_{};  // summed over the kept samples
    long samples_ = 0;
};

}  // namespace tramp
