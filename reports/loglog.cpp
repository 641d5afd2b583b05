#include "reports/loglog.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tramp::reports {

std::string loglog_chart(const std::string& title, const std::string& x_label, const std::string& y_label,
                         const std::vector<StyledLine>& lines) {
    double x_lo = std::numeric_limits<double>::infinity(), x_hi = 0, y_lo = x_lo, y_hi = 0;
    int hidden = 0;
    auto shown = [](const Point& p) { return std::isfinite(p.x) && std::isfinite(p.y) && p.x > 0 && p.y > 0; };
    for (const auto& l : lines)
        for (const Point& p : l.data.points) {
            if (!shown(p)) {
                ++hidden;
                continue;
            }
            x_lo = std::min(x_lo, p.x), x_hi = std::max(x_hi, p.x), y_lo = std::min(y_lo, p.y),
            y_hi = std::max(y_hi, p.y);
        }
    // Tall enough for the legend: one 18 px row per line beside the plot.
    Svg svg(1060, std::max(400.0, 28 + 18.0 * static_cast<double>(lines.size()) + 60), title);
    Plot plot(svg, log_axis(x_lo, x_hi, x_label), log_axis(y_lo, y_hi, y_label), 290, 80);
    plot.title(title);
    if (hidden > 0)
        svg.text({plot.right(), plot.top() - 10},
                 std::to_string(hidden) + " point" + (hidden == 1 ? "" : "s") + " ≤ 0 not drawn on the log scale",
                 {11, Anchor::end, false, "#555", 0});
    plot.frame();
    std::vector<LegendEntry> legend;
    for (const auto& l : lines) {
        std::vector<Point> points;
        for (const Point& p : l.data.points)
            if (shown(p)) points.push_back(plot.at(p.x, p.y));
        svg.polyline(points, l.stroke);
        if (l.markers)
            for (const Point& p : points) svg.circle(p, 3.2, {"white", 0.8, "", 1}, {l.stroke.colour, 1});
        legend.push_back({l.data.key, l.stroke, l.markers ? l.stroke.colour : "", {}});
    }
    plot.legend(legend);
    return svg.str();
}

}  // namespace tramp::reports
