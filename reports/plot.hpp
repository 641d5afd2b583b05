// A chart's frame on an Svg: the plotting area, two axes with round-number ticks, grid lines,
// axis labels with units and a legend. Charts map data through it and draw their own marks.
#pragma once

#include "reports/svg.hpp"
#include "reports/ticks.hpp"

#include <string>
#include <vector>

namespace tramp::reports {

struct Axis {
    Ticks ticks;
    std::string label;  // quantity and unit, e.g. "time t (s)"
};

// Linear axis over the data range [lo, hi] (padded to round ticks).
Axis linear_axis(double lo, double hi, std::string label, int target = 5);
// Log axis over the data range [lo, hi], both > 0.
Axis log_axis(double lo, double hi, std::string label);

struct LegendEntry {
    std::string label;
    Stroke stroke;  // the line as drawn in the chart
    std::string marker;  // fill colour of a round marker, empty for none
    Fill swatch;  // a filled box instead of a line (shaded areas), when its colour is set
};

class Plot {
public:
    // The plotting area is the document minus margins: left for y labels, bottom for x labels,
    // right for the legend when `legend_width` > 0.
    Plot(Svg& svg, Axis x, Axis y, double legend_width = 0, double left = 70, double top = 28);

    double px(double x) const;  // data → document coordinates; log axes map log10
    double py(double y) const;
    Point at(double x, double y) const { return {px(x), py(y)}; }
    double left() const { return left_; }
    double right() const { return right_; }
    double top() const { return top_; }
    double bottom() const { return bottom_; }
    // Whether a data value lies on the axis (a log axis takes only positive values).
    bool x_visible(double x) const;
    bool y_visible(double y) const;

    void title(const std::string& text);
    // Grid, ticks, tick labels, axis labels, border; `y_numbers` false for a categorical y axis
    // whose rows the chart labels itself.
    void frame(bool y_numbers = true);
    void legend(const std::vector<LegendEntry>& entries);

private:
    Svg& svg_;
    Axis x_, y_;
    double left_, right_, top_, bottom_;
};

}  // namespace tramp::reports

namespace tramp::reports {

// Dash patterns that tell lines of one colour apart: solid, dashed, dotted, dash-dot, fine dots,
// dash-dot-dot.
const char* dash_pattern(int i);

// Thins a long polyline for drawing (docs/cli.md, "Drawing the nets and curves"): per pixel
// column (points whose x has the same floor) it keeps at most two points, the lowest and the
// highest, in their original order (the lower alone when they are less than half a pixel apart),
// so peaks (apexes) and troughs survive and the line still spans every column's extent, while ten
// thousand samples become one or two per column. A non-finite
// point is kept where it is: it breaks the line where the data does.
std::vector<Point> thin_points(const std::vector<Point>& points);

}  // namespace tramp::reports
