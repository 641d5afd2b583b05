// Grouping the rows of a study table into the lines of a chart: one line per distinct key, in
// the order keys first appear, each with its points sorted along x.
#pragma once

#include "reports/svg.hpp"

#include <algorithm>
#include <string>
#include <vector>

namespace tramp::reports {

struct DataLine {
    std::string key;
    std::vector<Point> points;  // data coordinates
};

inline DataLine& line_for(std::vector<DataLine>& lines, const std::string& key) {
    for (auto& l : lines)
        if (l.key == key) return l;
    lines.push_back({key, {}});
    return lines.back();
}

inline void sort_along_x(std::vector<DataLine>& lines) {
    for (auto& l : lines)
        std::sort(l.points.begin(), l.points.end(), [](const Point& a, const Point& b) { return a.x < b.x; });
}

}  // namespace tramp::reports
