#include "tables/bench_tables.hpp"

#include "tables/csv.hpp"
#include "tables/table_reader.hpp"

#include <optional>

namespace tramp {

namespace {

const std::vector<std::string> kCompareColumns = {"engine", "n",   "contact", "threads",
                                                  "ratio",  "low", "high",    "verdict"};
const std::vector<std::string> kHistoryColumns = {
    "commit", "date", "engine", "n", "contact", "threads", "node_steps_per_second", "cpu_model", "load"};

std::optional<SpeedVerdict> verdict_named(std::string_view text) {
    for (SpeedVerdict v : {SpeedVerdict::slower, SpeedVerdict::same, SpeedVerdict::faster})
        if (text == verdict_name(v)) return v;
    return std::nullopt;
}

}  // namespace

void write_bench_compare(const std::filesystem::path& path, const std::vector<BenchCompareRow>& rows) {
    std::vector<std::vector<std::string>> out;
    for (const auto& r : rows)
        out.push_back({r.engine, std::to_string(r.n), std::to_string(r.contact), std::to_string(r.threads),
                       csv::format_number(r.speed.ratio), csv::format_number(r.speed.low),
                       csv::format_number(r.speed.high), verdict_name(r.verdict)});
    csv::write_file_atomic(path, kCompareColumns, out);
}

std::vector<BenchCompareRow> read_bench_compare(const std::filesystem::path& path) {
    const TableReader t(path, kCompareColumns);
    std::vector<BenchCompareRow> rows;
    for (std::size_t i = 0; i < t.size(); ++i) {
        BenchCompareRow r;
        r.engine = t.text(i, "engine");
        r.n = static_cast<int>(t.integer(i, "n"));
        r.contact = static_cast<int>(t.integer(i, "contact"));
        r.threads = static_cast<int>(t.integer(i, "threads"));
        r.speed = {t.number(i, "ratio"), t.number(i, "low"), t.number(i, "high")};
        r.verdict = t.word(i, "verdict", verdict_named, "verdict (slower, same or faster)");
        rows.push_back(r);
    }
    return rows;
}

void write_bench_history(const std::filesystem::path& path, const std::vector<BenchHistoryRow>& rows) {
    std::vector<std::vector<std::string>> out;
    for (const auto& r : rows)
        out.push_back({r.commit, r.date, r.engine, std::to_string(r.n), std::to_string(r.contact),
                       std::to_string(r.threads), csv::format_number(r.node_steps_per_second), r.cpu_model,
                       csv::format_number(r.load)});
    csv::write_file_atomic(path, kHistoryColumns, out);
}

std::vector<BenchHistoryRow> read_bench_history(const std::filesystem::path& path) {
    const TableReader t(path, kHistoryColumns);
    std::vector<BenchHistoryRow> rows;
    for (std::size_t i = 0; i < t.size(); ++i)
        rows.push_back({t.text(i, "commit"), t.text(i, "date"), t.text(i, "engine"),
                        static_cast<int>(t.integer(i, "n")), static_cast<int>(t.integer(i, "contact")),
                        static_cast<int>(t.integer(i, "threads")), t.number(i, "node_steps_per_second"),
                        t.text(i, "cpu_model"), t.number(i, "load")});
    return rows;
}

}  // namespace tramp
