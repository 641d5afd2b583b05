#include "reports/plot.hpp"

#include "reports/palette.hpp"

#include <algorithm>
#include <cmath>

namespace tramp::reports {

Axis linear_axis(double lo, double hi, std::string label, int target) {
    return {linear_ticks(lo, hi, target), std::move(label)};
}

Axis log_axis(double lo, double hi, std::string label) { return {log_ticks(lo, hi), std::move(label)}; }

namespace {

double fraction(const Ticks& t, double v) {
    if (t.log) return (std::log10(v) - std::log10(t.lo)) / (std::log10(t.hi) - std::log10(t.lo));
    return (v - t.lo) / (t.hi - t.lo);
}

const Stroke grid_stroke{"#dddddd", 1, "", 1};
const Stroke minor_stroke{"#eeeeee", 1, "", 1};
const Stroke axis_stroke{"#444444", 1, "", 1};
const TextStyle tick_text{11, Anchor::middle, false, "#333", 0};

}  // namespace

Plot::Plot(Svg& svg, Axis x, Axis y, double legend_width, double left, double top)
    : svg_(svg),
      x_(std::move(x)),
      y_(std::move(y)),
      left_(left),
      right_(svg.width() - 16 - legend_width),
      top_(top),
      bottom_(svg.height() - 46) {}

double Plot::px(double x) const { return left_ + fraction(x_.ticks, x) * (right_ - left_); }
double Plot::py(double y) const { return bottom_ - fraction(y_.ticks, y) * (bottom_ - top_); }

bool Plot::x_visible(double x) const { return std::isfinite(x) && (!x_.ticks.log || x > 0); }
bool Plot::y_visible(double y) const { return std::isfinite(y) && (!y_.ticks.log || y > 0); }

void Plot::title(const std::string& text) { svg_.text({left_, top_ - 10}, text, {13, Anchor::start, true, "#222", 0}); }

void Plot::frame(bool y_numbers) {
    for (double v : x_.ticks.minor) svg_.line({px(v), top_}, {px(v), bottom_}, minor_stroke);
    for (double v : y_.ticks.minor) svg_.line({left_, py(v)}, {right_, py(v)}, minor_stroke);
    for (double v : x_.ticks.major) {
        svg_.line({px(v), top_}, {px(v), bottom_}, grid_stroke);
        svg_.line({px(v), bottom_}, {px(v), bottom_ + 4}, axis_stroke);
        svg_.text({px(v), bottom_ + 16}, tick_label(v, x_.ticks), tick_text);
    }
    TextStyle y_text = tick_text;
    y_text.anchor = Anchor::end;
    for (double v : y_.ticks.major) {
        if (!y_numbers) break;
        svg_.line({left_, py(v)}, {right_, py(v)}, grid_stroke);
        svg_.line({left_ - 4, py(v)}, {left_, py(v)}, axis_stroke);
        svg_.text({left_ - 7, py(v) + 4}, tick_label(v, y_.ticks), y_text);
    }
    svg_.rect(left_, top_, right_ - left_, bottom_ - top_, axis_stroke, {});
    svg_.text({(left_ + right_) / 2, bottom_ + 36}, x_.label, {12, Anchor::middle, false, "#222", 0});
    svg_.text({16, (top_ + bottom_) / 2}, y_.label, {12, Anchor::middle, false, "#222", -90});
}

void Plot::legend(const std::vector<LegendEntry>& entries) {
    const double x = right_ + 14;
    double y = top_ + 8;
    for (const auto& e : entries) {
        if (e.swatch.colour != "none") {
            svg_.rect(x, y - 6, 22, 12, {}, e.swatch);
        } else {
            svg_.line({x, y}, {x + 22, y}, e.stroke);
        }
        if (!e.marker.empty()) svg_.circle({x + 11, y}, 3.5, {"white", 1, "", 1}, {e.marker, 1});
        svg_.text({x + 28, y + 4}, e.label, {11, Anchor::start, false, "#222", 0});
        y += 18;
    }
}

}  // namespace tramp::reports

namespace tramp::reports {

const char* dash_pattern(int i) {
    // Six, so each integrator of the engine comparison (five of the model's, Bullet's) has its own.
    static const char* const patterns[] = {"", "7 4", "2 3", "9 3 2 3", "1 2", "12 3 2 3 2 3"};
    return patterns[((i % 6) + 6) % 6];
}

namespace {
constexpr double kHalfPixel = 0.5;
}  // namespace

std::vector<Point> thin_points(const std::vector<Point>& points) {
    std::vector<Point> kept;
    std::size_t i = 0;
    while (i < points.size()) {
        const double column = std::floor(points[i].x);
        std::size_t end = i;
        std::size_t low = i, high = i;
        // Non-finite points are kept as they are: they break the line where the data does.
        if (!std::isfinite(points[i].x) || !std::isfinite(points[i].y)) {
            kept.push_back(points[i++]);
            continue;
        }
        while (end + 1 < points.size() && std::isfinite(points[end + 1].x) && std::isfinite(points[end + 1].y) &&
               std::floor(points[end + 1].x) == column) {
            ++end;
            if (points[end].y < points[low].y) low = end;
            if (points[end].y > points[high].y) high = end;
        }
        kept.push_back(points[std::min(low, high)]);
        // Both extremes only where they are half a pixel apart or more: nearer, one point draws
        // the column as the two would.
        if (low != high && points[high].y - points[low].y >= kHalfPixel) kept.push_back(points[std::max(low, high)]);
        i = end + 1;
    }
    return kept;
}

}  // namespace tramp::reports
