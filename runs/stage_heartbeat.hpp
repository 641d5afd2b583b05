// A stage that runs long says so (docs/cli.md, `tramp run`): from kQuietSeconds of wall time on,
// and every kQuietSeconds after, one line on stderr naming the stage, its steps so far and its
// most, and the time taken, so a slow judge is never silent. A stage that ends sooner prints
// nothing.
#pragma once

#include <chrono>
#include <iostream>
#include <sstream>
#include <string>

namespace tramp {

// 10 s: a stage no longer than that (every stage of the default validate) stays quiet.
inline constexpr double kQuietSeconds = 10;

class StageHeartbeat {
public:
    // `label`: "seed_loaded bullet loaded"; `most_steps`: the stage's steps at most.
    StageHeartbeat(std::string label, long most_steps)
        : label_(std::move(label)), most_steps_(most_steps), start_(Clock::now()), next_(kQuietSeconds) {}

    // After step `k` of the stage: the clock is read every 256 steps.
    void step(long k) {
        if (k % 256 != 0) return;
        const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
        if (elapsed < next_) return;
        next_ = elapsed + kQuietSeconds;
        std::ostringstream line;
        line << "tramp: " << label_ << ": step " << k << " of at most " << most_steps_ << " after " << elapsed
             << " s\n";
        std::cerr << line.str() << std::flush;
    }

private:
    using Clock = std::chrono::steady_clock;
    std::string label_;
    long most_steps_;
    Clock::time_point start_;
    double next_;  // s after the start at which the next line is due
};

}  // namespace tramp
