// The errors an engine throws that the suite tells apart from any other: a run that blew up
// (SimulationError, a failure of its stage at the time it happened) and a dt the engine's
// stability estimate refuses before anything runs (StabilityRefusal, a note or the job's `refused`).
#pragma once

#include <stdexcept>
#include <string>

namespace tramp {

// A run that blew up: the message says when, where and why; time() is the simulated time (s).
class SimulationError : public std::runtime_error {
public:
    SimulationError(const std::string& message, double time) : std::runtime_error(message), time_(time) {}
    double time() const { return time_; }

private:
    double time_;
};

// A dt refused by the estimate: before a run starts, naming the estimate and a dt that works.
class StabilityRefusal : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

}  // namespace tramp
