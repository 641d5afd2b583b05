#include "runs/output_budget.hpp"

#include "core/byte_size.hpp"
#include "runs/ball_csv.hpp"
#include "tables/case_table.hpp"

#include <cmath>
#include <cstdio>
#include <string>

namespace tramp {

std::uintmax_t estimated_output_bytes(const std::vector<RunJob>& jobs, int frame_stride) {
    double bytes = 0;  // a double: an absurd duration must overflow to a refusal, not wrap
    for (const RunJob& job : jobs) {
        if (job.engine == "exact" || !job.stages.dynamic) continue;
        const CaseSpec& c = *job.spec;
        const double steps = std::ceil(c.run.duration / c.run.dt);
        const double nodes = c.scene.total_nodes();
        bytes += (steps / static_cast<double>(ball_csv_stride(c.run.dt)) + 2) * kBallRowBytes;
        bytes += 5 * (nodes + 1) * kSnapshotRowBytes;
        if (frame_stride > 0) bytes += (steps / frame_stride + 1) * (nodes + 1) * kFrameNodeBytes;
    }
    return bytes >= 1.8e19 ? UINTMAX_MAX : static_cast<std::uintmax_t>(bytes);
}

void require_room_for(const std::filesystem::path& out, std::uintmax_t bytes, std::size_t jobs) {
    std::error_code error;
    const auto space = std::filesystem::space(out, error);
    if (error || bytes <= space.available) return;  // an unknown free space refuses nothing
    throw InputError(out.string() + ": the runs would write about " + gigabytes(static_cast<double>(bytes)) + " (" +
                     std::to_string(jobs) + " runs, ball.csv at one row per ms of simulated time), more than the " +
                     gigabytes(static_cast<double>(space.available)) +
                     " free there; shorten duration or drop --frames");
}

}  // namespace tramp
