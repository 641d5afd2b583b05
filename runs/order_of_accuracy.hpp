// The observed order of accuracy of an engine's scheme on a free linear net (docs/metrics.md,
// `observed_order`): the engine runs the case at dt, dt/2, dt/4 and dt/8; each level's error is the
// largest |probe_w − exact| over the metric instants (probe_w_k and probe_w_end) against engine
// `modal_exact`, its round-off the largest |probe_w − modal| against engine `modal` at the same
// scheme and dt. The order is the least-squares slope of log error over log dt on the levels whose
// error is at least 1e3 times their round-off, when at least three are.
#pragma once

#include "tables/case_table.hpp"

#include <optional>
#include <string>
#include <vector>

namespace tramp {

inline constexpr int kOrderLevels = 4;  // dt, dt/2, dt/4, dt/8
// A level counts when its error is this many times its round-off: the slope then measures the
// scheme, not the round-off floor it sinks to at small dt (1e3: the floor moves the slope by 1e-3).
inline constexpr double kErrorOverRoundOff = 1e3;
inline constexpr int kLeastLevels = 3;

struct OrderLevel {
    double dt = 0;  // s
    double error = 0;  // m, largest |engine − modal_exact| over the instants
    double round_off = 0;  // m, largest |engine − modal| over the instants
    bool counts = false;
};

struct ObservedOrder {
    std::vector<OrderLevel> levels;
    std::optional<double> order;
    std::string why;  // why no order, one line
};

// Throws std::invalid_argument when the case's scene is one the modal engines refuse, or has no
// probe (docs/metrics.md, a free net's metrics).
ObservedOrder observed_order(const CaseSpec& c, const std::string& engine);

}  // namespace tramp
