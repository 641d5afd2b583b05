// Which nodes a picture of the nets draws (docs/cli.md, "Drawing the nets"): at most
// kDrawnLinesPerAxis grid lines per axis of each net, plus the nodes near the ball. The one rule
// that replay.csv is written by (runs/) and that the report's scene pictures and replays are
// drawn by (reports/), so a 201 × 201 net costs a picture what a 21 × 21 one does.
#pragma once

#include "core/scene.hpp"

#include <functional>
#include <vector>

namespace tramp {

// K: grid lines kept per axis of a net; a net of n ≤ K keeps every line.
inline constexpr int kDrawnLinesPerAxis = 21;
// Near the ball: a node within this many ball radii of the ball's centre, where the net is dented
// and a thinned grid would cut the dent's shape.
inline constexpr double kNearBallRadii = 1.5;
// At most this many near nodes, the nearest first: bounds a picture of a fine net under a ball.
inline constexpr int kNearBallNodeLimit = 256;

// `count` of the indices 0 … n−1 spread evenly from the first to the last, both included: i·(n−1)/(count−1)
// rounded; every index when n ≤ count.
std::vector<int> spread_evenly(int n, int count);

// The grid-line indices kept of a net of n lines: spread_evenly(n, K), so both edges (the fixed
// boundary) are kept.
std::vector<int> drawn_lines(int n);

// Node index (into the concatenated arrays) → its position (m).
using NodePosition = std::function<Vec3(int)>;

// The nodes within kNearBallRadii radii of `ball` (centre, m), nearest first, at most
// kNearBallNodeLimit; none for a scene without a ball.
std::vector<int> nodes_near_ball(const Scene& scene, const NodePosition& position, const Vec3& ball);

// Every drawn node, ascending: each net's nodes on a kept line in both directions (the lattice
// of drawn_lines × drawn_lines) and the nodes near the ball.
std::vector<int> drawn_nodes(const Scene& scene, const NodePosition& position, const Vec3& ball);

// A net picture's drawing of those nodes: each kept grid line (per net, rows of constant iy then
// columns of constant ix) through its nodes on kept lines and the near nodes on it, in order, and
// the near nodes on no kept line, to be drawn as dots.
struct DrawnGrid {
    std::vector<std::vector<int>> lines;
    std::vector<int> dots;
};
DrawnGrid drawn_grid(const Scene& scene, const NodePosition& position, const Vec3& ball);

}  // namespace tramp
