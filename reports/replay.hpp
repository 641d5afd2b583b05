// The replay of a case (docs/cli.md, `tramp report`): the nets' drawn nodes (replay.csv, already
// decimated by tables/drawn_nodes.hpp) and the ball in the y–z plane, frame by frame, with a
// play/pause button and a time slider, driven by one small inline script (kReplayScript) and the
// frames' data inline beside it: nothing is fetched.
#pragma once

#include "reports/run_data.hpp"
#include "tables/replay_table.hpp"

#include <string>

namespace tramp::reports {

// Every frame of replay.csv (kReplayFrames + 1) goes into the page, fewer spread evenly over the
// run when the frames' nodes would pass kReplayPageBytes: a page with thirty replays stays far
// under 1.5 MB (the default validate's 27 take 0.16 MB).
inline constexpr int kReplayPageFrames = kReplayFrames + 1;
inline constexpr std::size_t kReplayPageBytes = 16000;

// The <figure> of the first engine of `c` with a replay.csv (model first); empty for a case
// without a ball or without a replay.
std::string replay_figure(const CaseData& c);

// The script that plays every replay figure of the page, once, after the last of them.
extern const char* const kReplayScript;

}  // namespace tramp::reports
