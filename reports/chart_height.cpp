// Ball height z(t) for one case.
#include "reports/charts.hpp"
#include "reports/number_format.hpp"
#include "reports/palette.hpp"
#include "reports/phases.hpp"
#include "reports/plot.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tramp::reports {

namespace {

// Where apex_k is reached: truth.csv holds no apex time, so at the mark of the engine whose
// apex_k is nearest the converged value (its flight is the most like the true one), else where
// the flight begins.
std::optional<double> apex_time(const ConvergedApex& a, const std::vector<std::vector<ApexMark>>& marks) {
    std::optional<double> t;
    double nearest = INFINITY;
    for (const auto& engine_marks : marks)
        for (const ApexMark& m : engine_marks)
            if (m.k == a.k && std::abs(m.z - a.value) < nearest) nearest = std::abs(m.z - a.value), t = m.t;
    return t ? t : a.flight_begin;
}

// A black bar across the apex with its error bar: ±error_estimate, with caps; at this scale the
// error is often thinner than a pixel, which is the point (the tooltip gives it).
void draw_converged_apex(Svg& svg, const Plot& plot, const ConvergedApex& a, double t) {
    const Point p = plot.at(t, a.value);
    const double up = plot.at(t, a.value + a.error_estimate).y, down = plot.at(t, a.value - a.error_estimate).y;
    const std::string tip = "converged apex_" + std::to_string(a.k) + " = " + display_number(a.value) + " ± " +
        display_number(a.error_estimate) + " m (truth.csv)";
    const Stroke bar{palette::black, 1.6, "", 1};
    svg.line({p.x, up}, {p.x, down}, bar, tip);
    svg.line({p.x - 4, up}, {p.x + 4, up}, bar);
    svg.line({p.x - 4, down}, {p.x + 4, down}, bar);
    svg.line({p.x - 11, p.y}, {p.x + 11, p.y}, {palette::black, 2.4, "", 1}, tip);
}

// The span of every finite sample and apex, the converged apexes included (s, m).
struct HeightExtent {
    double t_lo = std::numeric_limits<double>::infinity(), t_hi = -t_lo, z_lo = t_lo, z_hi = -t_lo;
};
HeightExtent height_extent(const std::vector<HeightSeries>& series, const std::vector<ConvergedApex>& converged) {
    HeightExtent e;
    for (const auto& s : series) {
        for (std::size_t i = 0; i < s.ball->t.size(); ++i) {
            if (!std::isfinite(s.ball->t[i]) || !std::isfinite(s.ball->z[i])) continue;
            e.t_lo = std::min(e.t_lo, s.ball->t[i]), e.t_hi = std::max(e.t_hi, s.ball->t[i]);
            e.z_lo = std::min(e.z_lo, s.ball->z[i]), e.z_hi = std::max(e.z_hi, s.ball->z[i]);
        }
        for (const double a : s.apexes)
            if (std::isfinite(a)) e.z_lo = std::min(e.z_lo, a), e.z_hi = std::max(e.z_hi, a);
    }
    for (const auto& a : converged)
        if (std::isfinite(a.value)) e.z_lo = std::min(e.z_lo, a.value), e.z_hi = std::max(e.z_hi, a.value);
    return e;
}

// Every engine's apex marks, numbered, with a legend entry per engine that has apexes.
void draw_apex_marks(Svg& svg, const Plot& plot, const std::vector<HeightSeries>& series,
                     const std::vector<std::vector<ApexMark>>& marks, std::vector<LegendEntry>& legend) {
    for (std::size_t i = 0; i < series.size(); ++i) {
        const auto& s = series[i];
        const std::string colour = palette::engine(s.engine);
        for (const ApexMark& m : marks[i]) {
            const Point p = plot.at(m.t, m.z);
            svg.circle(p, 4.5, {"white", 1.2, "", 1}, {colour, 1},
                       s.engine + " apex_" + std::to_string(m.k) + " = " + display_number(m.z) + " m at t ≈ " +
                           display_number(m.t, 4) + " s");
            // Labels above for the first engine, below for the others, so two engines' marks at
            // the same apex do not print over each other.
            svg.text({p.x, i == 0 ? p.y - 8 : p.y + 17}, std::to_string(m.k), {10, Anchor::middle, false, colour, 0});
        }
        if (!s.apexes.empty()) legend.push_back({s.engine + " apex_k", {}, colour, {}});
    }
}

}  // namespace

std::string height_chart(const std::string& case_name, const std::vector<HeightSeries>& series,
                         std::optional<double> horizon, const std::vector<ConvergedApex>& converged) {
    const auto [t_lo, t_hi, z_lo, z_hi] = height_extent(series, converged);
    Svg svg(1060, 340, "ball height of " + case_name);
    Plot plot(svg, linear_axis(t_lo, t_hi, "time t (s)", 8), linear_axis(z_lo, z_hi, "ball centre height z (m)"), 170);
    plot.title("Ball height — " + case_name);

    // Shading first, so lines and marks stay on top.
    std::vector<LegendEntry> legend;
    for (const auto& s : series) {
        const std::string colour = palette::engine(s.engine);
        for (const Interval& run : contact_phases(*s.ball))
            svg.rect(
                plot.px(run.begin), plot.top(), plot.px(run.end) - plot.px(run.begin), plot.bottom() - plot.top(), {},
                {colour, 0.14},
                s.engine + " contact phase " + display_number(run.begin, 4) + "–" + display_number(run.end, 4) + " s");
    }
    const bool beyond = horizon && std::isfinite(*horizon) && *horizon < t_hi;
    if (beyond) {
        const double from = plot.px(std::max(*horizon, t_lo));
        svg.rect(from, plot.top(), plot.px(t_hi) - from, plot.bottom() - plot.top(), {}, {palette::grey, 0.22},
                 "beyond the predictable horizon: from t = " + display_number(*horizon, 4) +
                     " s the converged truth depends on a 1e-9 m nudge of the start (truth.csv)");
        svg.text({from + 4, plot.top() + 12}, "beyond the horizon", {10, Anchor::start, true, "#444", 0});
    }
    plot.frame();
    for (std::size_t i = 0; i < series.size(); ++i) {
        const auto& s = series[i];
        const std::string colour = palette::engine(s.engine);
        // The first engine solid and wider; later ones dashed on top, so identical curves stay visible.
        const Stroke stroke{colour, i == 0 ? 2.0 : 1.6, dash_pattern(static_cast<int>(i)), 1};
        std::vector<Point> points;
        for (std::size_t k = 0; k < s.ball->t.size(); ++k) points.push_back(plot.at(s.ball->t[k], s.ball->z[k]));
        svg.lines({thin_points(points)}, stroke);
        legend.push_back({s.engine, stroke, "", {}});
        legend.push_back({s.engine + " in contact", {}, "", {colour, 0.14}});
    }
    std::vector<std::vector<ApexMark>> marks;
    for (const auto& s : series) marks.push_back(locate_apexes(*s.ball, s.apexes));
    draw_apex_marks(svg, plot, series, marks, legend);
    // On top of the engines' marks: the truth they are judged by.
    bool any_converged = false;
    for (const auto& a : converged)
        if (const auto t = apex_time(a, marks); t && std::isfinite(*t) && std::isfinite(a.value)) {
            draw_converged_apex(svg, plot, a, *t);
            any_converged = true;
        }
    if (any_converged) legend.push_back({"converged apex ± error", {palette::black, 2.4, "", 1}, "", {}});
    if (beyond) legend.push_back({"past the horizon", {}, "", {palette::grey, 0.22}});
    plot.legend(legend);
    return svg.str();
}

}  // namespace tramp::reports
