// The grouped checks' difference against their tolerance: one bar per line on a log scale.
#include "reports/charts.hpp"
#include "reports/number_format.hpp"
#include "reports/palette.hpp"
#include "reports/plot.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace tramp::reports {

namespace {

// The axis spans the finite positive ratios and always includes 1 (the tolerance) with a decade
// of room on each side; zero differences sit at its left end. Beyond 10⁻¹⁰ and 10⁶ nothing is
// learned about closeness to 1; such bars stop at the edge and their labels still give the true
// ratio.
std::pair<double, double> ratio_axis(const std::vector<CheckLine>& lines) {
    double lo = std::numeric_limits<double>::infinity(), hi = 10;
    for (const auto& line : lines) {
        const auto r = line.check->ratio();
        if (r && std::isfinite(*r) && *r > 0) lo = std::min(lo, *r), hi = std::max(hi, *r);
    }
    lo = std::min(std::isfinite(lo) ? lo : 0.1, 0.1);
    return {std::max(lo, 1e-10), std::min(hi, 1e6)};
}

// One check's bar on its row (or, for a check judged by nothing or missing, why there is none).
void check_bar(Svg& svg, const Plot& plot, const Ticks& x, const CheckLine& line, double top, double row_h) {
    const CheckRow& c = *line.check;
    const double mid = top + row_h / 2;
    const std::string colour = c.passed() ? palette::pass : fails_validation(c.status) ? palette::fail : palette::grey;
    svg.text({plot.left() - 8, mid + 4}, line.label(), {11, Anchor::end, false, "#222", 0});
    const auto r = c.ratio();
    const std::string tip = line.label() + ": " + c.status_text() + ", difference " + display_number(c.difference) +
        ", tolerance " + display_number(c.tolerance) + " (" + c.kind_text() + ")";
    if (c.unpredictable() || c.skipped()) {  // judged by nothing: the reason instead of a bar
        svg.text({plot.left() + 6, mid + 4}, c.status_text() + ": " + c.reason,
                 {11, Anchor::start, true, palette::grey, 0});
        return;
    }
    if (!r) {
        svg.text({plot.left() + 6, mid + 4}, "MISSING: no value to compare",
                 {11, Anchor::start, true, palette::fail, 0});
        return;
    }
    const double end = *r <= x.lo ? plot.left() : *r >= x.hi ? plot.right() : plot.px(*r);
    svg.rect(plot.left(), top + 3, std::max(end - plot.left(), 2.0), row_h - 6, {}, {colour, 0.85}, tip);
    std::string note = c.status_text() + " " + display_number(*r, 3);
    if (*r == 0) note = c.status_text() + " (difference 0)";
    // The note goes right of the bar, or right of the tolerance line when it would cross it.
    double note_x = std::min(end, plot.right() - 80) + 5;
    const double note_w = 6.0 * static_cast<double>(note.size());
    if (note_x < plot.px(1) && note_x + note_w > plot.px(1) - 2) note_x = plot.px(1) + 5;
    svg.text({note_x, mid + 4}, note, {10, Anchor::start, false, "#222", 0});
}

}  // namespace

std::string checks_chart(const std::vector<CheckLine>& lines) {
    const auto [lo, hi] = ratio_axis(lines);
    const double row_h = 18, label_w = 470;
    std::size_t headings = 0;
    for (std::size_t i = 0; i < lines.size(); ++i) headings += i == 0 || lines[i].regression != lines[i - 1].regression;
    const double rows = static_cast<double>(std::max<std::size_t>(lines.size() + headings, 1));
    Svg svg(1060, 28 + rows * row_h + 8 + 46, "checks: difference / tolerance");
    Ticks y;
    y.lo = 0, y.hi = rows, y.major = {0, rows};
    Plot plot(svg, log_axis(lo, hi, "difference / tolerance (log scale; the check fails above 1)"), {y, ""}, 0,
              label_w);
    svg.text({10, 18}, "Checks — difference against tolerance", {13, Anchor::start, true, "#222", 0});
    plot.frame(false);
    const Ticks x = log_ticks(lo, hi);
    // A heading row above the validation lines and one above the regression lines.
    std::size_t row = 0;
    for (std::size_t i = 0; i < lines.size(); ++i) {
        if (i == 0 || lines[i].regression != lines[i - 1].regression) {
            const double y = plot.top() + static_cast<double>(row++) * row_h + row_h / 2 + 4;
            svg.text(
                {plot.left() - 8, y},
                lines[i].regression ? "Regression (against baseline)" : "Validation (exact, converged, another engine)",
                {12, Anchor::end, true, "#222", 0});
        }
        check_bar(svg, plot, x, lines[i], plot.top() + static_cast<double>(row++) * row_h, row_h);
    }
    // The tolerance: a check fails to the right of this line.
    svg.line({plot.px(1), plot.top()}, {plot.px(1), plot.bottom()}, {palette::black, 1.8, "5 3", 1});
    svg.text({plot.px(1) + 4, plot.top() - 4}, "tolerance", {10, Anchor::start, false, "#222", 0});
    return svg.str();
}

}  // namespace tramp::reports
