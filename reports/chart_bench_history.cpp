// The model's speed commit by commit (bench_history.csv): node-steps per second against the
// commits numbered in the order the history first records them, one line per scene.
#include "reports/charts.hpp"
#include "reports/palette.hpp"
#include "reports/plot.hpp"
#include "reports/series_groups.hpp"

#include <algorithm>

namespace tramp::reports {

std::string bench_history_chart(const std::vector<BenchHistoryRow>& rows) {
    // Commits in order of first appearance: the history is appended one run at a time.
    std::vector<std::string> commits;
    std::vector<DataLine> lines;
    double y_hi = 0;
    for (const auto& r : rows) {
        auto at = std::find(commits.begin(), commits.end(), r.commit);
        if (at == commits.end()) at = commits.insert(commits.end(), r.commit);
        const std::string key = r.engine + " n = " + std::to_string(r.n) + (r.contact ? ", contact" : ", no contact") +
            (r.threads == 1 ? ", 1 thread" : ", " + std::to_string(r.threads) + " threads");
        // In millions: tick labels of whole numbers (2.5e8 and 3e8 would both print as 3e+08).
        const double millions = r.node_steps_per_second / 1e6;
        line_for(lines, key).points.push_back({static_cast<double>(at - commits.begin()), millions});
        y_hi = std::max(y_hi, millions);
    }
    sort_along_x(lines);
    // Tall enough for the legend: one 18 px row per line beside the plot.
    Svg svg(1060, std::max(400.0, 28 + 18.0 * static_cast<double>(lines.size()) + 60), "Benchmark — history");
    const double last = std::max(1.0, static_cast<double>(commits.size()) - 1);
    // The speed axis starts at 0, so a step in the line is seen at its true relative size.
    Plot plot(svg, linear_axis(0, last, "commit number, oldest first (the table below names them)"),
              linear_axis(0, y_hi, "million node-steps per second"), 290, 80);
    plot.title("Benchmark — node-steps per second per commit");
    plot.frame();
    std::vector<LegendEntry> legend;
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const Stroke stroke{palette::series(static_cast<int>(i)), 1.8, "", 1};
        std::vector<Point> points;
        for (const Point& p : lines[i].points) points.push_back(plot.at(p.x, p.y));
        svg.polyline(points, stroke);
        for (const Point& p : points) svg.circle(p, 3.2, {"white", 0.8, "", 1}, {stroke.colour, 1});
        legend.push_back({lines[i].key, stroke, stroke.colour, {}});
    }
    plot.legend(legend);
    return svg.str();
}

}  // namespace tramp::reports
