// Throughput against problem size: node-steps per second for nets of n² nodes.
#include "reports/charts.hpp"
#include "reports/loglog.hpp"
#include "reports/palette.hpp"

namespace tramp::reports {

std::string bench_chart(const std::vector<BenchRow>& points) {
    // Colour by engine + integrator, dash by threads and contact.
    std::vector<DataLine> data;
    std::vector<std::string> schemes, variants;
    auto index_of = [](std::vector<std::string>& list, const std::string& key) {
        for (std::size_t i = 0; i < list.size(); ++i)
            if (list[i] == key) return static_cast<int>(i);
        list.push_back(key);
        return static_cast<int>(list.size() - 1);
    };
    std::vector<std::pair<int, int>> styles;
    for (const auto& p : points) {
        const std::string scheme = p.engine + " " + p.integrator;
        const std::string variant = std::to_string(p.threads) + (p.threads == 1 ? " thread" : " threads") +
            (p.contact ? ", contact" : ", no contact");
        const std::string key = scheme + " · " + variant;
        const std::size_t before = data.size();
        line_for(data, key).points.push_back(
            {static_cast<double>(p.n) * static_cast<double>(p.n), p.node_steps_per_second()});
        if (data.size() != before) styles.push_back({index_of(schemes, scheme), index_of(variants, variant)});
    }
    sort_along_x(data);
    std::vector<StyledLine> lines;
    for (std::size_t i = 0; i < data.size(); ++i)
        lines.push_back({data[i], {palette::series(styles[i].first), 1.8, dash_pattern(styles[i].second), 1}, true});
    return loglog_chart("Benchmark — throughput", "nodes per net n²", "node-steps per second", lines);
}

}  // namespace tramp::reports
