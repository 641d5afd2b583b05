// A picture of one case's scene: the nets and the ball projected from 3D at the snapshot moments.
#include "core/state.hpp"
#include "reports/charts.hpp"
#include "reports/number_format.hpp"
#include "reports/palette.hpp"
#include "reports/plot.hpp"
#include "tables/drawn_nodes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tramp::reports {

namespace {

// A fixed oblique view from +x, 20° above the horizon: world y runs to the right, z up, and
// nearer nodes (larger x) sit lower, so a flat net shows as a shallow band and a tilted one
// (theta_x turns it in the y–z plane) keeps its true slope.
constexpr double kElevation = 20.0 * 3.14159265358979323846 / 180.0;
Point project(const Vec3& p) { return {p.y(), p.z() * std::cos(kElevation) - p.x() * std::sin(kElevation)}; }

// "(x, y, z) m", built by appending: GCC 12 warns falsely (-Wrestrict) on "(" + std::string.
std::string point_text(const Vec3& p) {
    std::string s = "(";
    s += display_number(p.x(), 4);
    s += ", ";
    s += display_number(p.y(), 4);
    s += ", ";
    s += display_number(p.z(), 4);
    s += ") m";
    return s;
}

struct Panel {
    std::string title;
    std::string engine;
    const std::vector<Vec3>* nodes;
    Vec3 ball;
};

struct Box {
    double u_lo = std::numeric_limits<double>::infinity(), u_hi = -u_lo, v_lo = u_lo, v_hi = -u_lo;
    void add(Point p, double r = 0) {
        if (!std::isfinite(p.x) || !std::isfinite(p.y)) return;
        u_lo = std::min(u_lo, p.x - r), u_hi = std::max(u_hi, p.x + r);
        v_lo = std::min(v_lo, p.y - r), v_hi = std::max(v_hi, p.y + r);
    }
};

// The panels: every snapshot of every engine; without snapshots, the flat scene at t = 0 (its
// nodes kept in `flat`, which the panel points into).
std::vector<std::vector<Panel>> collect_panels(const CaseData& c, const std::optional<Scene>& scene,
                                               std::vector<Vec3>& flat) {
    std::vector<std::vector<Panel>> rows;
    for (const auto& run : c.runs) {
        if (run.frames.empty()) continue;
        rows.emplace_back();
        for (const auto& f : run.frames)
            rows.back().push_back(
                {run.engine + " · t = " + display_number(f.time, 4) + " s", run.engine, &f.nodes, f.ball});
    }
    if (rows.empty() && scene) {
        const NodeArrays positions = flat_positions(*scene);
        for (int i = 0; i < positions.size(); ++i) flat.push_back(positions.at(i));
        rows.push_back({{"t = 0 (flat nets; no snapshots were written)", "", &flat,
                         scene->ball ? scene->ball->position : Vec3::Zero()}});
    }
    return rows;
}

// Where one panel's picture sits in the page, at the one scale every panel shares.
struct PanelView {
    Box box;  // the projected region with room for a whole ball
    double ox = 0, oy = 0;  // page position of box's top-left corner
    double scale = 0;  // page units per metre
    Point to_svg(const Vec3& world) const {
        const Point q = project(world);
        return Point{ox + (q.x - box.u_lo) * scale, oy + (box.v_hi - q.y) * scale};
    }
};

// Each net decimated for drawing (tables/drawn_nodes.hpp: its kept grid lines, one path for all,
// and the nodes near the ball off them as dots) when the scene says which nodes are linked; else
// the nodes alone.
void draw_nets(Svg& svg, const std::optional<Scene>& scene, const std::vector<Vec3>& nodes, const Vec3& ball,
               const PanelView& view) {
    if (!scene || static_cast<int>(nodes.size()) < scene->total_nodes()) {
        for (const Vec3& n : nodes) svg.circle(view.to_svg(n), 1.2, {}, {"#444444", 1});
        return;
    }
    const DrawnGrid grid = drawn_grid(
        *scene, [&nodes](int k) { return nodes[static_cast<std::size_t>(k)]; }, ball);
    std::vector<std::vector<Point>> lines;
    for (const auto& line : grid.lines) {
        lines.emplace_back();
        for (const int i : line) lines.back().push_back(view.to_svg(nodes[static_cast<std::size_t>(i)]));
    }
    svg.lines(lines, {"#444444", 0.9, "", 0.9});
    for (const int i : grid.dots) svg.circle(view.to_svg(nodes[static_cast<std::size_t>(i)]), 0.9, {}, {"#444444", 1});
}

// The ball as a circle while it is inside the framed region; outside it, an arrow on the
// region's edge pointing towards it, labelled with its height.
void draw_ball(Svg& svg, const Panel& p, double radius, const Box& region, const PanelView& view, double x0,
               double panel_w) {
    const std::string colour = p.engine.empty() ? palette::blue : palette::engine(p.engine);
    const std::string where = point_text(p.ball);
    const Point q = project(p.ball);
    const Point edge{std::clamp(q.x, region.u_lo, region.u_hi), std::clamp(q.y, region.v_lo, region.v_hi)};
    if (edge.x == q.x && edge.y == q.y) {
        svg.circle(view.to_svg(p.ball), radius * view.scale, {colour, 1.5, "", 1}, {colour, 0.25},
                   "ball centre " + where + ", radius " + display_number(radius) + " m");
        return;
    }
    // Document y runs down.
    const Point tip{view.ox + (edge.x - view.box.u_lo) * view.scale, view.oy + (view.box.v_hi - edge.y) * view.scale};
    const double dx = q.x - edge.x, dy = -(q.y - edge.y), len = std::hypot(dx, dy);
    const double ux = dx / len, uy = dy / len;
    svg.polygon({tip,
                 {tip.x - 15 * ux - 6 * uy, tip.y - 15 * uy + 6 * ux},
                 {tip.x - 15 * ux + 6 * uy, tip.y - 15 * uy - 6 * ux}},
                {colour, 1, "", 1}, {colour, 1});
    const bool right_half = tip.x > x0 + panel_w / 2;
    // On a white box, so the label stays legible over a net.
    const std::string label = "ball at z = " + display_number(p.ball.z(), 3) + " m";
    const double label_w = 6.0 * static_cast<double>(label.size()), lx = right_half ? tip.x - 18 : tip.x + 18;
    svg.rect(right_half ? lx - label_w - 2 : lx - 2, tip.y - 18 * uy - 7, label_w + 4, 14, {}, {"white", 0.85});
    svg.text({lx, tip.y - 18 * uy + 4}, label, {10, right_half ? Anchor::end : Anchor::start, false, colour, 0});
}

// A scale bar of a round length, and how the picture was taken.
void draw_scale_bar(Svg& svg, double span_u, double scale, double width, double height, double gap) {
    const double bar = nice_step(span_u, 4);
    const double by = height - 12;
    svg.line({gap, by}, {gap + bar * scale, by}, {"#222222", 2, "", 1});
    svg.text({gap + bar * scale + 6, by + 4}, display_number(bar) + " m", {11, Anchor::start, false, "#222", 0});
    svg.text({width - gap, by + 4}, "seen from +x, 20° above the horizon: y to the right, z up",
             {11, Anchor::end, false, "#555", 0});
}

}  // namespace

std::string scene_chart(const CaseData& c) {
    const std::optional<Scene> scene = c.spec ? std::optional<Scene>(c.spec->scene) : std::nullopt;
    const bool has_ball = scene && scene->ball;
    const double radius = has_ball ? scene->ball->radius : 0;
    std::vector<Vec3> flat;
    const std::vector<std::vector<Panel>> rows = collect_panels(c, scene, flat);

    // The picture frames the nets and the ball where it starts. A ball that leaves that region
    // (it fell past the nets) is drawn as an arrow at the edge, pointing to it, rather than
    // shrinking the nets to specks to keep it in view.
    Box region;
    for (const auto& row : rows)
        for (const auto& p : row)
            for (const Vec3& n : *p.nodes) region.add(project(n));
    if (has_ball && !rows.empty()) region.add(project(rows.front().front().ball), radius);
    if (rows.empty() || !(region.u_hi > region.u_lo) || !(region.v_hi >= region.v_lo)) {
        Svg svg(1060, 60, "scene of " + c.name);
        svg.text({10, 34}, "No snapshots and no scene table for " + c.name + ": nothing to draw.");
        return svg.str();
    }
    const double pad = 0.06 * std::max(region.u_hi - region.u_lo, region.v_hi - region.v_lo);
    region.u_lo -= pad, region.u_hi += pad, region.v_lo -= pad, region.v_hi += pad;
    PanelView view;
    // Room for a whole ball whose centre is anywhere in the region.
    view.box = region;
    view.box.u_lo -= radius, view.box.u_hi += radius, view.box.v_lo -= radius, view.box.v_hi += radius;

    // One scale for every panel, so motion between moments and engines is comparable.
    std::size_t columns = 1;
    for (const auto& row : rows) columns = std::max(columns, row.size());
    const double width = 1060, gap = 12, title_h = 18;
    const double panel_w = (width - gap * static_cast<double>(columns + 1)) / static_cast<double>(columns);
    const double span_u = std::max(view.box.u_hi - view.box.u_lo, 1e-9),
                 span_v = std::max(view.box.v_hi - view.box.v_lo, 1e-9);
    view.scale = std::min((panel_w - 8) / span_u, 320.0 / span_v);
    const double panel_h = span_v * view.scale + 8;
    const double height = static_cast<double>(rows.size()) * (panel_h + title_h + gap) + gap + 26;
    Svg svg(width, height, "scene of " + c.name);

    for (std::size_t r = 0; r < rows.size(); ++r)
        for (std::size_t k = 0; k < rows[r].size(); ++k) {
            const Panel& p = rows[r][k];
            const double x0 = gap + static_cast<double>(k) * (panel_w + gap);
            const double y0 = gap + static_cast<double>(r) * (panel_h + title_h + gap);
            svg.text({x0 + 2, y0 + 12}, p.title, {11, Anchor::start, true, "#222", 0});
            svg.rect(x0, y0 + title_h, panel_w, panel_h, {"#cccccc", 1, "", 1}, {"#fbfbfb", 1});
            // Centre the picture in its panel.
            view.ox = x0 + (panel_w - span_u * view.scale) / 2;
            view.oy = y0 + title_h + 4;
            draw_nets(svg, scene, *p.nodes, p.ball, view);
            if (has_ball) draw_ball(svg, p, radius, region, view, x0, panel_w);
        }

    draw_scale_bar(svg, span_u, view.scale, width, height, gap);
    return svg.str();
}

}  // namespace tramp::reports
