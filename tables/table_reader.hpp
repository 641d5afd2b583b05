// Reading one of a run's output tables with the project's CSV reader: required columns looked up
// by name (extra columns are ignored, so a newer writer's additions do not break an older
// reader), and every problem reported as an InputError naming file, line and column. The readers
// of the output tables (reports/, tables/bench_tables) all read through it.
#pragma once

#include "core/input_error.hpp"
#include "tables/csv.hpp"

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace tramp {

class TableReader {
public:
    // Reads `path`; throws InputError when it is missing, malformed or lacks a required column.
    TableReader(const std::filesystem::path& path, const std::vector<std::string>& required);

    const csv::Table& table() const { return table_; }
    std::size_t size() const { return table_.rows.size(); }

    const std::string& text(std::size_t row, const std::string& column) const;
    // A case or engine name: the text, which must be an identifier (core/identifier.hpp, checked by
    // tables/names.hpp), else InputError "<file>:<line>:<column>: <kind> '...' is not a valid name: ...".
    const std::string& name(std::size_t row, const std::string& column, std::string_view kind) const;
    // A number as csv::format_number writes it: decimal, or nan / inf / -inf.
    double number(std::size_t row, const std::string& column) const;
    // An empty cell is no value (checks.csv leaves a value that was not produced empty).
    std::optional<double> optional_number(std::size_t row, const std::string& column) const;
    long integer(std::size_t row, const std::string& column) const;
    // A list joined by `separator` (an empty cell: none), each item checked by `problem` (the item's
    // fault, nothing when it is good), else InputError
    // "<file>:<line>:<column>: column '<column>': '<item>' <fault>".
    std::vector<std::string> list(
        std::size_t row, const std::string& column, std::string_view separator,
        const std::function<std::optional<std::string>(std::string_view)>& problem = nullptr) const;
    // A word of a closed set (a check's status or kind): `parse` (text → optional value) decides,
    // else InputError "<file>:<line>:<column>: column '<column>': '<text>' is not a <what>".
    template <typename Parse>
    auto word(std::size_t row, const std::string& column, Parse parse, std::string_view what) const {
        const csv::Cell& c = cell(row, column);
        if (auto value = parse(c.text)) return *value;
        throw_not_a(c, column, what);
    }

private:
    const csv::Cell& cell(std::size_t row, const std::string& column) const;
    [[noreturn]] void throw_not_a(const csv::Cell& c, const std::string& column, std::string_view what) const;
    csv::Table table_;
};

}  // namespace tramp
