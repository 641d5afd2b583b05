// A small SVG writer: one document built element by element into a string. Every text and
// attribute value goes through xml_escaped (tables/xml_text.hpp), so a case description with <&>"
// cannot break the markup of the page it ends up in.
#pragma once

#include "tables/xml_text.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace tramp::reports {

// A coordinate or length with at most two decimals and no trailing zeros: charts hold thousands
// of points, and 1/100 px is below what any screen shows.
std::string svg_number(double value);

struct Point {
    double x = 0, y = 0;
};

struct Stroke {
    std::string colour = "none";
    double width = 1;
    std::string dash;  // SVG stroke-dasharray, empty for solid
    double opacity = 1;
};

struct Fill {
    std::string colour = "none";
    double opacity = 1;
};

enum class Anchor { start, middle, end };

struct TextStyle {
    double size = 12;
    Anchor anchor = Anchor::start;
    bool bold = false;
    std::string colour = "#222";
    double rotate = 0;  // degrees about the anchor point, e.g. −90 for a y-axis label
};

class Svg {
public:
    Svg(double width, double height, std::string_view title);

    double width() const { return width_; }
    double height() const { return height_; }

    // `tooltip` becomes a <title> child: shown on hover without any script.
    void line(Point a, Point b, const Stroke& stroke, std::string_view tooltip = {});
    // Non-finite points break the line into separate pieces instead of corrupting the path.
    void polyline(const std::vector<Point>& points, const Stroke& stroke);
    // Many lines of one stroke as one <path>, each point to a tenth of a unit, relative to the
    // one before: the compact form of a long curve or of a net's grid lines (a tenth of a pixel
    // is below what a screen shows). Non-finite points break a line, as in polyline.
    void lines(const std::vector<std::vector<Point>>& pieces, const Stroke& stroke);
    void polygon(const std::vector<Point>& points, const Stroke& stroke, const Fill& fill);
    void rect(double x, double y, double w, double h, const Stroke& stroke, const Fill& fill,
              std::string_view tooltip = {});
    void circle(Point centre, double radius, const Stroke& stroke, const Fill& fill, std::string_view tooltip = {});
    void text(Point at, std::string_view content, const TextStyle& style = {});

    // The finished document.
    std::string str() const;

private:
    void element(std::string_view open, std::string_view tooltip);
    double width_, height_;
    std::string body_;
};

}  // namespace tramp::reports
