#include "reports/svg.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace tramp::reports {

std::string svg_number(double value) {
    if (!std::isfinite(value)) return "0";
    char text[32];
    std::snprintf(text, sizeof text, "%.2f", value);
    std::string s = text;
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
    if (s == "-0") s = "0";
    return s;
}

namespace {

std::string stroke_attributes(const Stroke& s) {
    std::string a = " stroke=\"" + xml_escaped(s.colour) + "\"";
    if (s.colour != "none") {
        a += " stroke-width=\"" + svg_number(s.width) + "\"";
        if (!s.dash.empty()) a += " stroke-dasharray=\"" + xml_escaped(s.dash) + "\"";
        if (s.opacity < 1) a += " stroke-opacity=\"" + svg_number(s.opacity) + "\"";
    }
    return a;
}

std::string fill_attributes(const Fill& f) {
    std::string a = " fill=\"" + xml_escaped(f.colour) + "\"";
    if (f.colour != "none" && f.opacity < 1) a += " fill-opacity=\"" + svg_number(f.opacity) + "\"";
    return a;
}

std::string points_attribute(const std::vector<Point>& points) {
    std::string a;
    for (const Point& p : points) {
        if (!a.empty()) a += ' ';
        a += svg_number(p.x) + "," + svg_number(p.y);
    }
    return a;
}

// Tenths of a unit as path data writes them: "12.3", ".5", "-.5", "3".
std::string tenths_text(long tenths) {
    const long whole = std::labs(tenths) / 10, tenth = std::labs(tenths) % 10;
    std::string s = tenths < 0 ? "-" : "";
    if (whole != 0 || tenth == 0) s += std::to_string(whole);
    if (tenth != 0) s += '.', s += static_cast<char>('0' + tenth);
    return s;
}

// Appends a number of path data: a separator only where the number would otherwise run into
// the one before (a sign starts a new number; so does a second point).
void append_path_number(std::string& d, long tenths) {
    const std::string text = tenths_text(tenths);
    const std::size_t last = d.find_last_of(" MLml-");
    const bool previous_has_point = d.find('.', last == std::string::npos ? 0 : last) != std::string::npos;
    const char end = d.empty() ? 'M' : d.back();
    const bool joins = text[0] == '-' || end == 'M' || end == 'l' || (text[0] == '.' && previous_has_point);
    if (!joins) d += ' ';
    d += text;
}

// One piece of path data: an absolute move to its first point, then relative lines. On the grid
// of tenths, a point where the one before is adds nothing and a run of equal steps is one straight
// step: both are written as the one step they draw.
void append_piece(std::string& d, const std::vector<Point>& piece) {
    long x = std::lround(piece[0].x * 10), y = std::lround(piece[0].y * 10);
    d += 'M';
    append_path_number(d, x);
    append_path_number(d, y);
    d += 'l';
    long run_x = 0, run_y = 0, step_x = 0, step_y = 0;  // the pending straight run and its step
    auto write_run = [&] {
        if (run_x == 0 && run_y == 0) return;
        append_path_number(d, run_x);
        append_path_number(d, run_y);
    };
    for (std::size_t i = 1; i < piece.size(); ++i) {
        const long nx = std::lround(piece[i].x * 10), ny = std::lround(piece[i].y * 10);
        const long dx = nx - x, dy = ny - y;
        x = nx, y = ny;
        if (dx == 0 && dy == 0) continue;
        if (dx == step_x && dy == step_y) {
            run_x += dx, run_y += dy;
            continue;
        }
        write_run();
        run_x = step_x = dx, run_y = step_y = dy;
    }
    write_run();
    if (d.back() == 'l') d += "0 0";  // every point on the first: a dot, as a polyline draws it
}

}  // namespace

Svg::Svg(double width, double height, std::string_view title) : width_(width), height_(height) {
    body_ = "<title>" + xml_escaped(title) + "</title>\n";
}

void Svg::element(std::string_view open, std::string_view tooltip) {
    body_ += open;
    if (tooltip.empty()) {
        body_ += "/>\n";
        return;
    }
    // The tag name is what follows '<' up to the first space.
    const std::string_view name = open.substr(1, open.find(' ') - 1);
    body_ += "><title>" + xml_escaped(tooltip) + "</title></" + std::string(name) + ">\n";
}

void Svg::line(Point a, Point b, const Stroke& stroke, std::string_view tooltip) {
    element("<line x1=\"" + svg_number(a.x) + "\" y1=\"" + svg_number(a.y) + "\" x2=\"" + svg_number(b.x) + "\" y2=\"" +
                svg_number(b.y) + "\"" + stroke_attributes(stroke),
            tooltip);
}

void Svg::polyline(const std::vector<Point>& points, const Stroke& stroke) {
    std::vector<Point> piece;
    auto flush = [&] {
        if (piece.size() >= 2)
            element("<polyline points=\"" + points_attribute(piece) + "\" fill=\"none\"" + stroke_attributes(stroke) +
                        " stroke-linejoin=\"round\"",
                    {});
        piece.clear();
    };
    for (const Point& p : points) {
        if (std::isfinite(p.x) && std::isfinite(p.y))
            piece.push_back(p);
        else
            flush();
    }
    flush();
}

void Svg::lines(const std::vector<std::vector<Point>>& pieces, const Stroke& stroke) {
    std::string d;
    std::vector<Point> piece;
    auto flush = [&] {
        if (piece.size() >= 2) append_piece(d, piece);
        piece.clear();
    };
    for (const auto& points : pieces) {
        for (const Point& p : points) {
            if (std::isfinite(p.x) && std::isfinite(p.y) && std::abs(p.x) < 1e12 && std::abs(p.y) < 1e12)
                piece.push_back(p);
            else
                flush();
        }
        flush();
    }
    if (d.empty()) return;
    element("<path d=\"" + d + "\" fill=\"none\"" + stroke_attributes(stroke) + " stroke-linejoin=\"round\"", {});
}

void Svg::polygon(const std::vector<Point>& points, const Stroke& stroke, const Fill& fill) {
    for (const Point& p : points)
        if (!std::isfinite(p.x) || !std::isfinite(p.y)) return;
    element("<polygon points=\"" + points_attribute(points) + "\"" + fill_attributes(fill) + stroke_attributes(stroke),
            {});
}

void Svg::rect(double x, double y, double w, double h, const Stroke& stroke, const Fill& fill,
               std::string_view tooltip) {
    element("<rect x=\"" + svg_number(x) + "\" y=\"" + svg_number(y) + "\" width=\"" + svg_number(std::max(0.0, w)) +
                "\" height=\"" + svg_number(std::max(0.0, h)) + "\"" + fill_attributes(fill) +
                stroke_attributes(stroke),
            tooltip);
}

void Svg::circle(Point centre, double radius, const Stroke& stroke, const Fill& fill, std::string_view tooltip) {
    element("<circle cx=\"" + svg_number(centre.x) + "\" cy=\"" + svg_number(centre.y) + "\" r=\"" +
                svg_number(std::max(0.0, radius)) + "\"" + fill_attributes(fill) + stroke_attributes(stroke),
            tooltip);
}

void Svg::text(Point at, std::string_view content, const TextStyle& style) {
    static const char* const anchors[] = {"start", "middle", "end"};
    std::string open = "<text x=\"" + svg_number(at.x) + "\" y=\"" + svg_number(at.y) + "\" font-size=\"" +
        svg_number(style.size) + "\" fill=\"" + xml_escaped(style.colour) + "\"";
    if (style.anchor != Anchor::start)
        open += std::string(" text-anchor=\"") + anchors[static_cast<int>(style.anchor)] + "\"";
    if (style.bold) open += " font-weight=\"bold\"";
    if (style.rotate != 0)
        open +=
            " transform=\"rotate(" + svg_number(style.rotate) + " " + svg_number(at.x) + " " + svg_number(at.y) + ")\"";
    body_ += open + ">" + xml_escaped(content) + "</text>\n";
}

std::string Svg::str() const {
    const std::string w = svg_number(width_), h = svg_number(height_);
    // Width and height in px keep the chart at its designed size; the viewBox lets CSS shrink it.
    return "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + w + "\" height=\"" + h + "\" viewBox=\"0 0 " + w +
        " " + h + "\" font-family=\"DejaVu Sans, Verdana, sans-serif\" role=\"img\">\n" + body_ + "</svg>\n";
}

}  // namespace tramp::reports
