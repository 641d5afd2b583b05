#include "tables/drawn_nodes.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace tramp {

std::vector<int> spread_evenly(int n, int count) {
    std::vector<int> picked;
    if (n <= count) {
        for (int i = 0; i < n; ++i) picked.push_back(i);
        return picked;
    }
    if (count < 2) return count == 1 ? std::vector<int>{0} : picked;
    // Distinct since n > count: consecutive picks are (n−1)/(count−1) > 1 apart before rounding.
    for (int i = 0; i < count; ++i)
        picked.push_back(static_cast<int>(std::lround(static_cast<double>(i) * (n - 1) / (count - 1))));
    return picked;
}

std::vector<int> drawn_lines(int n) { return spread_evenly(n, kDrawnLinesPerAxis); }

std::vector<int> nodes_near_ball(const Scene& scene, const NodePosition& position, const Vec3& ball) {
    if (!scene.ball || !ball.allFinite()) return {};
    const double reach = kNearBallRadii * scene.ball->radius;
    std::vector<std::pair<double, int>> near;
    for (int i = 0; i < scene.total_nodes(); ++i) {
        const double d = (position(i) - ball).norm();
        if (d <= reach) near.push_back({d, i});
    }
    const std::size_t kept = std::min<std::size_t>(near.size(), kNearBallNodeLimit);
    std::partial_sort(near.begin(), near.begin() + static_cast<std::ptrdiff_t>(kept), near.end());
    std::vector<int> nodes;
    for (std::size_t k = 0; k < kept; ++k) nodes.push_back(near[k].second);
    return nodes;
}

std::vector<int> drawn_nodes(const Scene& scene, const NodePosition& position, const Vec3& ball) {
    std::vector<int> nodes = nodes_near_ball(scene, position, ball);
    for (std::size_t t = 0; t < scene.trampolines.size(); ++t) {
        const int n = scene.trampolines[t].n, offset = scene.node_offset(static_cast<int>(t));
        const std::vector<int> lines = drawn_lines(n);
        for (const int j : lines)
            for (const int i : lines) nodes.push_back(offset + i + n * j);
    }
    std::sort(nodes.begin(), nodes.end());
    nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
    return nodes;
}

DrawnGrid drawn_grid(const Scene& scene, const NodePosition& position, const Vec3& ball) {
    std::vector<char> near(static_cast<std::size_t>(scene.total_nodes()), 0);
    for (const int i : nodes_near_ball(scene, position, ball)) near[static_cast<std::size_t>(i)] = 1;
    DrawnGrid grid;
    for (std::size_t t = 0; t < scene.trampolines.size(); ++t) {
        const int n = scene.trampolines[t].n, offset = scene.node_offset(static_cast<int>(t));
        const std::vector<int> lines = drawn_lines(n);
        std::vector<char> kept(static_cast<std::size_t>(n), 0);
        for (const int l : lines) kept[static_cast<std::size_t>(l)] = 1;
        auto drawn_on_line = [&](int along, int node) {
            return kept[static_cast<std::size_t>(along)] || near[static_cast<std::size_t>(node)];
        };
        for (const int line : lines) {
            std::vector<int> along_x, along_y;
            for (int j = 0; j < n; ++j) {
                if (drawn_on_line(j, offset + j + n * line)) along_x.push_back(offset + j + n * line);
                if (drawn_on_line(j, offset + line + n * j)) along_y.push_back(offset + line + n * j);
            }
            grid.lines.push_back(std::move(along_x));
            grid.lines.push_back(std::move(along_y));
        }
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i)
                if (near[static_cast<std::size_t>(offset + i + n * j)] && !kept[static_cast<std::size_t>(i)] &&
                    !kept[static_cast<std::size_t>(j)])
                    grid.dots.push_back(offset + i + n * j);
    }
    return grid;
}

}  // namespace tramp
