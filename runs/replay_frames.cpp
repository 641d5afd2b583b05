#include "runs/replay_frames.hpp"

#include "tables/drawn_nodes.hpp"

#include <algorithm>

namespace tramp {

void append_replay_frame(const Scene& scene, const State& state, std::vector<ReplayRow>& rows) {
    const NodeArrays& p = state.position;
    for (const int i : drawn_nodes(
             scene, [&p](int k) { return p.at(k); }, state.ball_position))
        rows.push_back({state.time, i, p.at(i), state.ball_position});
}

long replay_row_budget(const Scene& scene) {
    long per_frame = kNearBallNodeLimit;
    for (const auto& t : scene.trampolines) {
        const long lines = std::min(t.n, kDrawnLinesPerAxis);
        per_frame += lines * lines;
    }
    return (kReplayFrames + 1) * per_frame;
}

}  // namespace tramp
