// What a run will write, estimated before anything runs: a duration whose files cannot fit is
// refused with the estimate, instead of a disk filling half-way through the run.
#pragma once

#include "core/input_error.hpp"
#include "runs/runner.hpp"

#include <cstdint>
#include <filesystem>
#include <vector>

namespace tramp {

// Upper bounds per row and per node (bytes), from the writers' formats: a ball.csv row is 9
// numbers of at most 24 characters (csv::format_number's 17 digits, sign, point, exponent) and
// their separators; a VTK frame holds each node's 3 coordinates and its two links to the next
// nodes; a snapshot or replay row 8 such numbers.
inline constexpr std::uintmax_t kBallRowBytes = 9 * 25;
inline constexpr std::uintmax_t kFrameNodeBytes = 3 * 25 + 2 * 24;
inline constexpr std::uintmax_t kSnapshotRowBytes = 8 * 25;

// The bytes the dynamic runs of `jobs` write under OUT, by file kind: ball.csv, snapshots.csv (only
// scenes of at most kSnapshotNodeLimit nodes have them), replay.csv (scenes with a ball, at most
// replay_row_budget rows) and frames every `frame_stride`-th step (0 for none). Static stages and
// metrics.csv are a few kilobytes.
struct OutputBytes {
    std::uintmax_t trajectory = 0;  // ball.csv
    std::uintmax_t snapshots = 0;  // snapshots.csv and replay.csv
    std::uintmax_t frames = 0;  // frames/
    std::uintmax_t total() const;
};

OutputBytes estimated_output_bytes(const std::vector<RunJob>& jobs, int frame_stride);

// InputError "<out>: the runs would write about <X> GB (<jobs> runs: <T> GB of ball.csv, <S> GB of
// snapshots and replays, <F> GB of frames), more than the <Y> GB free there; <advice>" when the bytes exceed
// the space available at `out`; the advice names what to change for the largest part.
void require_room_for(const std::filesystem::path& out, const OutputBytes& bytes, std::size_t jobs);

}  // namespace tramp
