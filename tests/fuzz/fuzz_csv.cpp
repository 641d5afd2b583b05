// fuzz_csv: arbitrary bytes into tramp::csv::parse (tables/csv.hpp), then every cell through
// parse_number and parse_integer. The only expected rejection is tramp::csv::Error with a one-line
// message; anything else (a crash, another exception, a sanitizer report, a hang, a broken
// invariant of the returned table) is a bug.
//
// Invariants checked on a table that parsed (all stated in tables/csv.hpp):
//   - every data row is exactly as wide as the header, and positions are 1-based;
//   - column(name) finds every header name;
//   - parse_number returns a finite value (the header promises "finite decimal number"), and
//     format_number of it reads back as exactly the same double;
//   - format_row of the header and rows reads back through parse as the same cell texts
//     ("so that parse() reads back every row written").
#include "fuzz_support.hpp"
#include "tables/csv.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace {

using tramp_fuzz::bug;

std::vector<std::string> texts(const std::vector<tramp::csv::Cell>& cells) {
    std::vector<std::string> out;
    for (const auto& c : cells) out.push_back(c.text);
    return out;
}

void check_positions(const tramp::csv::Table& table) {
    for (const auto& c : table.header)
        if (c.line < 1 || c.column < 1) bug("header cell with a position below 1", c.text);
    for (const auto& row : table.rows) {
        if (row.cells.size() != table.header.size()) bug("a row is not as wide as the header");
        if (row.line < 1) bug("row line below 1");
        for (const auto& c : row.cells)
            if (c.line < row.line || c.column < 1) bug("cell position before its row or below 1", c.text);
    }
    if (table.header.empty() && !table.rows.empty()) bug("rows without a header");
    for (std::size_t i = 0; i < table.header.size(); ++i)
        if (table.column(table.header[i].text) != static_cast<int>(i))
            bug("column() misses a header name", table.header[i].text);
}

void check_numbers(const tramp::csv::Table& table) {
    for (const auto& row : table.rows)
        for (const auto& cell : row.cells) {
            try {
                const double v = tramp::csv::parse_number(cell, table.file, "c");
                if (!std::isfinite(v)) bug("parse_number returned a non-finite value", cell.text);
                const std::string shown = tramp::csv::format_number(v);
                const double back = tramp::csv::parse_number({shown, 1, 1}, "fuzz.csv", "c");
                if (std::memcmp(&back, &v, sizeof v) != 0) bug("format_number does not read back exactly", shown);
            } catch (const tramp::csv::Error& e) {
                tramp_fuzz::require_one_line(e.what(), "parse_number csv::Error");
            }
            try {
                (void)tramp::csv::parse_integer(cell, table.file, "c");
            } catch (const tramp::csv::Error& e) {
                tramp_fuzz::require_one_line(e.what(), "parse_integer csv::Error");
            }
        }
}

void check_round_trip(const tramp::csv::Table& table) {
    if (table.header.empty() || !tramp_fuzz::strict()) return;
    std::string text = tramp::csv::format_row(texts(table.header));
    for (const auto& row : table.rows) text += tramp::csv::format_row(texts(row.cells));
    tramp::csv::Table back;
    try {
        back = tramp::csv::parse(text, "again.csv");
    } catch (const tramp::csv::Error& e) {
        bug("format_row output does not parse", e.what());
    }
    if (texts(back.header) != texts(table.header)) bug("header changed in a format_row round trip", text);
    if (back.rows.size() != table.rows.size()) bug("row count changed in a format_row round trip", text);
    for (std::size_t i = 0; i < table.rows.size(); ++i)
        if (texts(back.rows[i].cells) != texts(table.rows[i].cells))
            bug("row changed in a format_row round trip", text);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    tramp::csv::Table table;
    try {
        table = tramp::csv::parse(text, "fuzz.csv");
    } catch (const tramp::csv::Error& e) {
        tramp_fuzz::require_one_line(e.what(), "csv::Error");
        if (e.file() != "fuzz.csv") bug("csv::Error names another file", e.what());
        return 0;
    } catch (const std::exception& e) {
        bug("parse threw something other than csv::Error", e.what());
    } catch (...) {
        bug("parse threw a non-exception");
    }
    check_positions(table);
    check_numbers(table);
    check_round_trip(table);
    return 0;
}
