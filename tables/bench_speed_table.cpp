#include "tables/bench_speed_table.hpp"

#include "tables/csv.hpp"
#include "tables/table_reader.hpp"

namespace tramp {

namespace {

const std::vector<std::string> kColumns = {"engine",  "integrator", "n",       "threads",
                                           "contact", "steps",      "seconds", "node_steps_per_second"};

}  // namespace

void write_bench(const std::filesystem::path& path, const std::vector<BenchRow>& rows) {
    std::vector<std::vector<std::string>> out;
    for (const auto& r : rows)
        out.push_back({r.engine, r.integrator, std::to_string(r.n), std::to_string(r.threads),
                       std::to_string(r.contact), std::to_string(r.steps), csv::format_number(r.seconds),
                       csv::format_number(r.node_steps_per_second())});
    csv::write_file_atomic(path, kColumns, out);
}

std::vector<BenchRow> read_bench(const std::filesystem::path& path) {
    const TableReader t(path, kColumns);
    std::vector<BenchRow> rows;
    for (std::size_t i = 0; i < t.size(); ++i)
        rows.push_back({t.text(i, "engine"), t.text(i, "integrator"), static_cast<int>(t.integer(i, "n")),
                        static_cast<int>(t.integer(i, "threads")), static_cast<int>(t.integer(i, "contact")),
                        t.integer(i, "steps"), t.number(i, "seconds")});
    return rows;
}

}  // namespace tramp
