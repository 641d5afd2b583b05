#include "tables/work_precision_table.hpp"

#include "tables/csv.hpp"
#include "tables/table_reader.hpp"

namespace tramp {

namespace {

const std::vector<std::string> kColumns = {"case",        "engine",          "integrator",      "dt",
                                           "cpu_seconds", "metric",          "error",           "value",
                                           "reference",   "reference_error", "observe_seconds", "tolerance"};
const std::vector<std::string> kRequired = {"case", "engine", "integrator", "dt", "cpu_seconds", "metric", "error"};

}  // namespace

void write_work_precision(const std::filesystem::path& path, const std::vector<WorkPrecisionRow>& rows) {
    std::vector<std::vector<std::string>> out;
    for (const auto& p : rows)
        out.push_back({p.case_name, p.engine, p.integrator, csv::format_number(p.dt), csv::format_number(p.cpu_seconds),
                       p.metric, csv::format_number(p.error), csv::format_number(p.value),
                       csv::format_number(p.reference), csv::format_number(p.reference_error),
                       csv::format_number(p.observe_seconds), csv::format_number(p.tolerance)});
    csv::write_file_atomic(path, kColumns, out);
}

std::vector<WorkPrecisionRow> read_work_precision(const std::filesystem::path& path) {
    const TableReader t(path, kRequired);
    // A column the charts do not draw: read when the file has it.
    auto optional = [&](std::size_t i, const std::string& column) {
        return t.table().column(column) >= 0 ? t.number(i, column) : 0.0;
    };
    std::vector<WorkPrecisionRow> rows;
    for (std::size_t i = 0; i < t.size(); ++i) {
        WorkPrecisionRow p;
        p.case_name = t.text(i, "case");
        p.engine = t.text(i, "engine");
        p.integrator = t.text(i, "integrator");
        p.dt = t.number(i, "dt");
        p.cpu_seconds = t.number(i, "cpu_seconds");
        p.metric = t.text(i, "metric");
        p.error = t.number(i, "error");
        p.value = optional(i, "value");
        p.reference = optional(i, "reference");
        p.reference_error = optional(i, "reference_error");
        p.observe_seconds = optional(i, "observe_seconds");
        p.tolerance = optional(i, "tolerance");
        rows.push_back(std::move(p));
    }
    return rows;
}

}  // namespace tramp
