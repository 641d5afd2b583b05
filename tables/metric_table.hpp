// OUT/metrics.csv (docs/cli.md): one value per case, engine and metric, and
// OUT/cases/baseline.csv read the same way (its columns are the same). Written by `tramp run`,
// `validate` and `merge` and read by `merge` and `tramp report`, here alone.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace tramp {

struct MetricRow {
    std::string case_name;
    std::string engine;  // an engine, or `converged` for the truth validate judges against
    std::string metric;  // docs/metrics.md
    double value = 0;  // in the metric's SI unit (m, s, J, …)
    bool operator==(const MetricRow&) const = default;
};

// Columns case,engine,metric,value; written atomically.
void write_metrics(const std::filesystem::path& path, const std::vector<MetricRow>& rows);
// Throws InputError naming file, line and column for a missing column, a case or engine that is
// not a valid name, or a value that is not a number (nan, inf and -inf are numbers here).
std::vector<MetricRow> read_metrics(const std::filesystem::path& path);

}  // namespace tramp
