// The engine comparison in the manner of Erez, Tassa and Todorov (ICRA 2015, "Simulation tools for
// model-based robotics"): what accuracy each engine and integrator buys per CPU second, with
// the cost normalised by the simulated time so cases of any length compare.
#include "reports/charts.hpp"
#include "reports/loglog.hpp"
#include "reports/palette.hpp"

#include <algorithm>

namespace tramp::reports {

std::string engine_comparison_chart(const std::string& case_name, const std::string& metric,
                                    const std::vector<WorkPrecisionRow>& points, double simulated_seconds) {
    // Colour is the engine (as in every chart), dash the integrator, the same integrator dashed
    // alike in every engine.
    std::vector<std::string> integrators;
    std::vector<DataLine> data;
    for (const auto& p : points) {
        if (p.case_name != case_name || p.metric != metric || !(simulated_seconds > 0)) continue;
        line_for(data, p.engine + " " + p.integrator).points.push_back({p.cpu_seconds / simulated_seconds, p.error});
        if (std::find(integrators.begin(), integrators.end(), p.integrator) == integrators.end())
            integrators.push_back(p.integrator);
    }
    sort_along_x(data);
    std::vector<StyledLine> lines;
    for (const auto& l : data) {
        const std::string engine = l.key.substr(0, l.key.find(' '));
        const std::string integrator = l.key.substr(l.key.find(' ') + 1);
        const auto dash = std::find(integrators.begin(), integrators.end(), integrator) - integrators.begin();
        lines.push_back({l, {palette::engine(engine), 1.8, dash_pattern(static_cast<int>(dash)), 1}, true});
    }
    return loglog_chart("Engines compared — " + metric + " of " + case_name,
                        "integration CPU time per simulated second (s/s)", "relative error against the converged value",
                        lines);
}

}  // namespace tramp::reports
