#include "tables/metric_table.hpp"

#include "tables/csv.hpp"
#include "tables/table_reader.hpp"

namespace tramp {

namespace {

const std::vector<std::string> kColumns = {"case", "engine", "metric", "value"};

}  // namespace

void write_metrics(const std::filesystem::path& path, const std::vector<MetricRow>& rows) {
    std::vector<std::vector<std::string>> out;
    for (const auto& m : rows) out.push_back({m.case_name, m.engine, m.metric, csv::format_number(m.value)});
    csv::write_file_atomic(path, kColumns, out);
}

std::vector<MetricRow> read_metrics(const std::filesystem::path& path) {
    const TableReader t(path, kColumns);
    std::vector<MetricRow> rows;
    for (std::size_t i = 0; i < t.size(); ++i)
        rows.push_back(
            {t.name(i, "case", "case"), t.name(i, "engine", "engine"), t.text(i, "metric"), t.number(i, "value")});
    return rows;
}

}  // namespace tramp
