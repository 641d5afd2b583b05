// Stability map: the largest dt that stays stable against the contact stiffness, with the
// estimate the integrator enforces, so a reader sees how conservative the estimate is.
#include "reports/charts.hpp"
#include "reports/loglog.hpp"
#include "reports/palette.hpp"

namespace tramp::reports {

std::string stability_chart(const std::vector<StabilityRow>& points) {
    std::vector<DataLine> measured, estimated;
    for (const auto& p : points) {
        const std::string key = p.case_name + " " + p.integrator;
        line_for(measured, key + " · largest stable dt").points.push_back({p.contact_stiffness, p.dt_largest_stable});
        line_for(estimated, key + " · estimate").points.push_back({p.contact_stiffness, p.dt_estimate});
    }
    sort_along_x(measured);
    sort_along_x(estimated);
    std::vector<StyledLine> lines;
    for (std::size_t i = 0; i < measured.size(); ++i) {
        const char* colour = palette::series(static_cast<int>(i));
        lines.push_back({measured[i], {colour, 2, "", 1}, true});
        lines.push_back({estimated[i], {colour, 1.5, dash_pattern(1), 1}, false});
    }
    return loglog_chart("Stability map", "contact stiffness (N/m)", "time step dt (s)", lines);
}

}  // namespace tramp::reports
