#include "tables/failure_table.hpp"

#include "tables/csv.hpp"
#include "tables/table_reader.hpp"

#include <sstream>

namespace tramp {

namespace {

const std::vector<std::string> kColumns = {"case", "engine", "stage", "time", "message"};

}  // namespace

std::string format_failure(const FailureRow& f, FailureTime time) {
    std::ostringstream line;
    line << f.case_name << " " << f.engine << " " << f.stage;
    if (f.time > 0) {
        line << " at t = ";
        if (time == FailureTime::exact)
            line << csv::format_number(f.time);
        else
            line << f.time;
        line << " s";
    }
    line << ": " << f.message;
    return line.str();
}

void write_failures(const std::filesystem::path& path, const std::vector<FailureRow>& rows) {
    std::vector<std::vector<std::string>> out;
    for (const auto& f : rows) out.push_back({f.case_name, f.engine, f.stage, csv::format_number(f.time), f.message});
    csv::write_file_atomic(path, kColumns, out);
}

std::vector<FailureRow> read_failures(const std::filesystem::path& path) {
    const TableReader t(path, kColumns);
    std::vector<FailureRow> rows;
    for (std::size_t i = 0; i < t.size(); ++i)
        rows.push_back({t.name(i, "case", "case"), t.name(i, "engine", "engine"), t.text(i, "stage"),
                        t.number(i, "time"), t.text(i, "message")});
    return rows;
}

}  // namespace tramp
