// Metric definitions of spec §4, computed from a recorded trajectory or a static solution, so
// every engine is measured by the same code.
#pragma once

#include "suite/trajectory.hpp"

#include <optional>
#include <string>
#include <vector>

namespace tramp {

struct Metric {
    std::string name;
    double value = 0;
};
using Metrics = std::vector<Metric>;

std::optional<double> find_metric(const Metrics& metrics, const std::string& name);

// The stage of a job (suite/runner.hpp) that produces a metric: `rest` (rest_sag), `loaded`
// (loaded_sag, ball_rest_z), `start` (refused: decided before anything runs), else `dynamic`.
std::string stage_of(const std::string& metric);

// A contact or flight phase: samples [begin, end); `end` is the first sample of the next phase
// or the trajectory's size when the phase is still open.
struct Phase {
    bool contact = false;
    std::size_t begin = 0, end = 0;
    bool open = false;
};

// Phases from the first contact on. The ball is in contact while at least one node is within its
// radius; flight phases shorter than min_flight between two contact phases are chatter and are
// merged with the contact phases around them.
std::vector<Phase> contact_phases(const Trajectory& trajectory, double min_flight = 0.05);

// apex_k, contact_duration_k, touch_k and max_energy_gain.
Metrics dynamic_metrics(const Trajectory& trajectory, double min_flight = 0.05);

}  // namespace tramp

namespace tramp {

// `passed_through` (1 or 0) for a run with a ball: at some sample the ball was behind a net
// (Sample::behind_net: below the cell it is over) and touching no node — it went through (a heavy
// ball punching through, a small ball slipping between nodes) rather than being held or thrown
// back. A ball deep in a sagging net stays in front of its cell and does not count.
Metric passage_metric(const Trajectory& trajectory);

// `max_contacts` for a run with a ball: the most nodes in contact at one sample. A contact that
// stays local touches a few nodes around the impact however fine the net (hard_fine).
Metric contact_extent_metric(const Trajectory& trajectory);

}  // namespace tramp
