#include "tables/bench_tables.hpp"

#include "tables/case_table.hpp"
#include "tables/csv.hpp"

#include <optional>

namespace tramp {

namespace {

const std::vector<std::string> kCompareColumns = {"engine", "n",   "contact", "threads",
                                                  "ratio",  "low", "high",    "verdict"};
const std::vector<std::string> kHistoryColumns = {
    "commit", "date", "engine", "n", "contact", "threads", "node_steps_per_second", "cpu_model", "load"};

// The csv reader's error as bad input.
template <typename Parse>
auto rethrown(Parse parse) {
    try {
        return parse();
    } catch (const csv::Error& e) {
        throw InputError(e.what());
    }
}

// A table read with every column of `required` present; cells are looked up by name, so a
// column added later does not break the reader.
class Reader {
public:
    Reader(const std::filesystem::path& path, const std::vector<std::string>& required) {
        table_ = rethrown([&] { return csv::read_file(path); });
        for (const auto& name : required)
            if (table_.column(name) < 0) throw InputError(path.string() + ":1: missing column '" + name + "'");
    }
    const std::vector<csv::Row>& rows() const { return table_.rows; }
    const csv::Cell& cell(const csv::Row& row, const std::string& column) const {
        return row.cells[static_cast<std::size_t>(table_.column(column))];
    }
    const std::string& text(const csv::Row& row, const std::string& column) const { return cell(row, column).text; }
    double number(const csv::Row& row, const std::string& column) const {
        return rethrown([&] { return csv::parse_number(cell(row, column), table_.file, column); });
    }
    int integer(const csv::Row& row, const std::string& column) const {
        return static_cast<int>(rethrown([&] { return csv::parse_integer(cell(row, column), table_.file, column); }));
    }
    [[noreturn]] void not_a(const csv::Row& row, const std::string& column, const std::string& what) const {
        const csv::Cell& c = cell(row, column);
        throw InputError(table_.file + ":" + std::to_string(c.line) + ":" + std::to_string(c.column) + ": column '" +
                         column + "': " + csv::quoted_for_message(c.text) + " is not " + what);
    }

private:
    csv::Table table_;
};

std::optional<SpeedVerdict> verdict_named(const std::string& text) {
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
    const Reader t(path, kCompareColumns);
    std::vector<BenchCompareRow> rows;
    for (const auto& row : t.rows()) {
        BenchCompareRow r;
        r.engine = t.text(row, "engine");
        r.n = t.integer(row, "n");
        r.contact = t.integer(row, "contact");
        r.threads = t.integer(row, "threads");
        r.speed = {t.number(row, "ratio"), t.number(row, "low"), t.number(row, "high")};
        const auto verdict = verdict_named(t.text(row, "verdict"));
        if (!verdict) t.not_a(row, "verdict", "slower, same or faster");
        r.verdict = *verdict;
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
    const Reader t(path, kHistoryColumns);
    std::vector<BenchHistoryRow> rows;
    for (const auto& row : t.rows())
        rows.push_back({t.text(row, "commit"), t.text(row, "date"), t.text(row, "engine"), t.integer(row, "n"),
                        t.integer(row, "contact"), t.integer(row, "threads"), t.number(row, "node_steps_per_second"),
                        t.text(row, "cpu_model"), t.number(row, "load")});
    return rows;
}

}  // namespace tramp
