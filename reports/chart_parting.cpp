// A suspect's ball height against the consensus's, the tube around the consensus, and where they
// first part (reports/what_broke.hpp).
#include "reports/charts.hpp"
#include "reports/number_format.hpp"
#include "reports/palette.hpp"
#include "reports/plot.hpp"

#include <algorithm>
#include <cmath>

namespace tramp::reports {

namespace {

std::vector<Point> curve(const Plot& plot, const BallSeries& ball, double shift) {
    std::vector<Point> points;
    for (std::size_t k = 0; k < ball.t.size(); ++k) points.push_back(plot.at(ball.t[k], ball.z[k] + shift));
    return thin_points(points);
}

void extend(double& lo, double& hi, const std::vector<double>& values) {
    for (const double v : values)
        if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
}

}  // namespace

std::string parting_chart(const Parting& p) {
    double t_lo = INFINITY, t_hi = -INFINITY, z_lo = INFINITY, z_hi = -INFINITY;
    for (const BallSeries* b : {p.suspect, p.consensus}) extend(t_lo, t_hi, b->t), extend(z_lo, z_hi, b->z);
    Svg svg(1060, 300, p.suspect_engine + " against " + p.consensus_engine + " in " + p.case_name);
    Plot plot(svg, linear_axis(t_lo, t_hi, "time t (s)", 8), linear_axis(z_lo, z_hi, "ball centre height z (m)"), 190);
    plot.title("What broke — " + p.case_name + ": " + p.suspect_engine + " against the consensus (" +
               p.consensus_engine + ")");
    if (p.horizon && *p.horizon < t_hi) {
        const double from = plot.px(std::max(*p.horizon, t_lo));
        svg.rect(from, plot.top(), plot.px(t_hi) - from, plot.bottom() - plot.top(), {}, {palette::grey, 0.22},
                 "beyond the predictable horizon (truth.csv)");
    }
    plot.frame();
    const Stroke tube{palette::grey, 1, "3,3", 1};
    svg.lines({curve(plot, *p.consensus, p.tube)}, tube);
    svg.lines({curve(plot, *p.consensus, -p.tube)}, tube);
    const Stroke consensus{palette::engine(p.consensus_engine), 2, "", 1};
    const Stroke suspect{palette::engine(p.suspect_engine), 1.6, dash_pattern(1), 1};
    svg.lines({curve(plot, *p.consensus, 0)}, consensus);
    svg.lines({curve(plot, *p.suspect, 0)}, suspect);
    std::vector<LegendEntry> legend = {{p.consensus_engine + " (consensus)", consensus, "", {}},
                                       {p.suspect_engine + " (suspect)", suspect, "", {}},
                                       {"tube ± " + display_number(p.tube, 3) + " m", tube, "", {}}};
    if (p.parted) {
        const Stroke mark{palette::fail, 1.6, "", 1};
        svg.line({plot.px(*p.parted), plot.top()}, {plot.px(*p.parted), plot.bottom()}, mark,
                 "first parted by more than the tube at t = " + display_number(*p.parted, 4) + " s");
        legend.push_back({"parted at " + display_number(*p.parted, 4) + " s", mark, "", {}});
    }
    if (p.horizon && *p.horizon < t_hi) legend.push_back({"past the horizon", {}, "", {palette::grey, 0.22}});
    plot.legend(legend);
    return svg.str();
}

}  // namespace tramp::reports
