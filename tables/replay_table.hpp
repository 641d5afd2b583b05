// OUT/<case>/<engine>/replay.csv (docs/cli.md): the drawn nodes (tables/drawn_nodes.hpp) and the
// ball at up to kReplayFrames + 1 moments of a dynamic run with a ball, for the report's replay.
// snapshots.csv has the same columns (every node, five moments) and is written and read here too.
// Written by `tramp run` and `validate` (runs/), read by `tramp report`.
#pragma once

#include "core/scene.hpp"

#include <filesystem>
#include <vector>

namespace tramp {

// Moments of a replay after its start: a frame at t = 0 and at the end of each kReplayFrames-th
// part of the run, the last at its end. Fifty parts: 17 frames a second of a 3 s bounce.
inline constexpr int kReplayFrames = 50;

struct ReplayRow {
    double time = 0;  // s
    int node = 0;  // index into the concatenated node arrays (Scene::node_offset)
    Vec3 position = Vec3::Zero();  // the node's (m)
    Vec3 ball = Vec3::Zero();  // the ball centre at `time` (m)
    bool operator==(const ReplayRow&) const = default;
};

// Columns t,node,x,y,z,ball_x,ball_y,ball_z, rows of one moment together; written atomically.
void write_replay(const std::filesystem::path& path, const std::vector<ReplayRow>& rows);
// Throws InputError naming file, line and column for a missing column, a number that is none or
// a node that is not an index (a whole number from 0 to 99 999 999).
std::vector<ReplayRow> read_replay(const std::filesystem::path& path);

}  // namespace tramp
