// Work-precision: how much accuracy each engine and integrator buys per CPU second of integration
// (cpu_seconds: the steps alone, the observation apart).
#include "reports/charts.hpp"
#include "reports/loglog.hpp"
#include "reports/palette.hpp"

namespace tramp::reports {

std::string work_precision_chart(const std::string& case_name, const std::vector<WorkPrecisionRow>& points) {
    // Colour tells engine + integrator apart, dash the metric.
    std::vector<std::string> schemes, metrics;
    auto index_of = [](std::vector<std::string>& list, const std::string& key) {
        for (std::size_t i = 0; i < list.size(); ++i)
            if (list[i] == key) return static_cast<int>(i);
        list.push_back(key);
        return static_cast<int>(list.size() - 1);
    };
    std::vector<DataLine> data;
    std::vector<StyledLine> lines;
    for (const auto& p : points) {
        if (p.case_name != case_name) continue;
        const std::string scheme = p.engine + " " + p.integrator;
        DataLine& l = line_for(data, scheme + " · " + p.metric);
        l.points.push_back({p.cpu_seconds, p.error});
        index_of(schemes, scheme);
        index_of(metrics, p.metric);
    }
    sort_along_x(data);
    for (const auto& l : data) {
        const auto split = l.key.find(" · ");
        const int colour = index_of(schemes, l.key.substr(0, split));
        const int dash = index_of(metrics, l.key.substr(split + std::string(" · ").size()));
        lines.push_back({l, {palette::series(colour), 1.8, dash_pattern(dash), 1}, true});
    }
    return loglog_chart("Work–precision — " + case_name, "integration CPU time (s)",
                        "relative error |value − reference| / |reference|", lines);
}

}  // namespace tramp::reports
