#include "runs/output_budget.hpp"

#include "core/byte_size.hpp"
#include "core/engine_names.hpp"
#include "core/input_error.hpp"
#include "runs/ball_csv.hpp"
#include "runs/replay_frames.hpp"
#include "tables/case_table.hpp"

#include <cmath>
#include <cstdio>
#include <string>

namespace tramp {

namespace {

// Doubles while summing: an absurd duration must overflow to a refusal, not wrap.
std::uintmax_t saturated(double bytes) { return bytes >= 1.8e19 ? UINTMAX_MAX : static_cast<std::uintmax_t>(bytes); }

std::uintmax_t saturated_sum(std::uintmax_t a, std::uintmax_t b) { return a > UINTMAX_MAX - b ? UINTMAX_MAX : a + b; }

}  // namespace

std::uintmax_t OutputBytes::total() const { return saturated_sum(saturated_sum(trajectory, snapshots), frames); }

OutputBytes estimated_output_bytes(const std::vector<RunJob>& jobs, int frame_stride) {
    double trajectory = 0, snapshots = 0, frames = 0;
    for (const RunJob& job : jobs) {
        const EngineTraits* engine = find_engine(job.engine);
        if ((engine && !engine->dynamic) || !job.stages.dynamic) continue;  // a static solve writes no trajectory
        const CaseSpec& c = *job.spec;
        const double steps = std::ceil(c.run.duration / c.run.dt);
        const double nodes = c.scene.total_nodes();
        trajectory += (steps / static_cast<double>(ball_csv_stride(c.run.dt)) + 2) * kBallRowBytes;
        if (nodes <= kSnapshotNodeLimit) snapshots += 5 * (nodes + 1) * kSnapshotRowBytes;
        if (c.scene.ball) snapshots += static_cast<double>(replay_row_budget(c.scene) * kSnapshotRowBytes);
        if (frame_stride > 0) frames += (steps / frame_stride + 1) * (nodes + 1) * kFrameNodeBytes;
    }
    return {saturated(trajectory), saturated(snapshots), saturated(frames)};
}

void require_room_for(const std::filesystem::path& out, const OutputBytes& bytes, std::size_t jobs) {
    std::error_code error;
    const auto space = std::filesystem::space(out, error);
    if (error || bytes.total() <= space.available) return;  // an unknown free space refuses nothing
    auto size = [](std::uintmax_t b) { return gigabytes(static_cast<double>(b)); };
    // The advice is for the largest part: the trajectory grows with duration, the frames with
    // duration over --frames, the snapshots (five per run) with the net's nodes alone.
    const char* advice = "shorten duration";
    if (bytes.frames >= bytes.trajectory && bytes.frames >= bytes.snapshots)
        advice = "raise --frames or drop it";
    else if (bytes.snapshots >= bytes.trajectory)
        advice = "the snapshots (five per run) grow with the nodes: use a smaller n";
    throw InputError(out.string() + ": the runs would write about " + size(bytes.total()) + " (" +
                     std::to_string(jobs) + " runs: " + size(bytes.trajectory) + " of ball.csv at one row per ms of " +
                     "simulated time, " + size(bytes.snapshots) + " of snapshots and replays, " + size(bytes.frames) +
                     " of frames), more than the " + size(space.available) + " free there; " + advice);
}

}  // namespace tramp
