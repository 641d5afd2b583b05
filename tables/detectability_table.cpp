#include "tables/detectability_table.hpp"

#include "tables/csv.hpp"
#include "tables/table_reader.hpp"

namespace tramp {

namespace {

const std::vector<std::string> kColumns = {"parameter", "smallest_relative_change", "check"};
constexpr const char* kNone = "none";

}  // namespace

void write_detectability(const std::filesystem::path& path, const std::vector<DetectabilityRow>& rows) {
    std::vector<std::vector<std::string>> cells;
    for (const auto& r : rows)
        cells.push_back({r.parameter,
                         r.smallest_relative_change ? csv::format_number(*r.smallest_relative_change) : kNone,
                         r.check});
    csv::write_file_atomic(path, kColumns, cells);
}

std::vector<DetectabilityRow> read_detectability(const std::filesystem::path& path) {
    const TableReader table(path, kColumns);
    std::vector<DetectabilityRow> rows;
    for (std::size_t i = 0; i < table.size(); ++i) {
        DetectabilityRow r{table.text(i, "parameter"), std::nullopt, table.text(i, "check")};
        if (table.text(i, "smallest_relative_change") != kNone)
            r.smallest_relative_change = table.number(i, "smallest_relative_change");
        rows.push_back(r);
    }
    return rows;
}

}  // namespace tramp
