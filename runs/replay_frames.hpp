// The moments a dynamic run is pictured at, and the rows of its replay.csv (tables/replay_table.hpp):
// the drawn nodes (tables/drawn_nodes.hpp) and the ball at each of kReplayFrames + 1 moments, so a
// replay costs at most (kReplayFrames + 1) × (Σ over nets of min(n, K)² + kNearBallNodeLimit) rows
// whatever the net's size and the run's duration.
#pragma once

#include "core/state.hpp"
#include "tables/replay_table.hpp"

#include <vector>

namespace tramp {

// Whether step k of `steps` starts one of `parts` equal parts of the run or ends the last: the
// moments 0, 1/parts, …, 1 of it (steps ≥ 1).
inline bool is_picture_moment(long k, long steps, long parts) {
    return k == 0 || (k * parts) / steps != ((k - 1) * parts) / steps;
}

// The replay's rows at one moment of a scene with a ball, appended to `rows`.
void append_replay_frame(const Scene& scene, const State& state, std::vector<ReplayRow>& rows);

// The most rows a replay of `scene` holds (the budget above).
long replay_row_budget(const Scene& scene);

}  // namespace tramp
