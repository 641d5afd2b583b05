#include "tables/table_reader.hpp"

#include "core/input_error.hpp"
#include "tables/case_table.hpp"
#include "tables/names.hpp"

#include <algorithm>
#include <limits>

namespace tramp {

TableReader::TableReader(const std::filesystem::path& path, const std::vector<std::string>& required) {
    if (!std::filesystem::exists(path))
        throw InputError(path.string() + ": no such file (run `tramp run` or `tramp validate` first)");
    try {
        table_ = csv::read_file(path);
    } catch (const csv::Error& e) {
        throw InputError(e.what());
    }
    for (const auto& name : required)
        if (table_.column(name) < 0) throw InputError(path.string() + ":1: missing column '" + name + "'");
}

const csv::Cell& TableReader::cell(std::size_t row, const std::string& column) const {
    return table_.rows.at(row).cells.at(static_cast<std::size_t>(table_.column(column)));
}

void TableReader::throw_not_a(const csv::Cell& c, const std::string& column, std::string_view what) const {
    throw InputError(table_.file + ":" + std::to_string(c.line) + ":" + std::to_string(c.column) + ": column '" +
                     column + "': " + csv::quoted_for_message(c.text) + " is not a " + std::string(what));
}

const std::string& TableReader::text(std::size_t row, const std::string& column) const {
    return cell(row, column).text;
}

const std::string& TableReader::name(std::size_t row, const std::string& column, std::string_view kind) const {
    const csv::Cell& c = cell(row, column);
    require_name(c, table_.file, kind);
    return c.text;
}

std::vector<std::string> TableReader::list(
    std::size_t row, const std::string& column, std::string_view separator,
    const std::function<std::optional<std::string>(std::string_view)>& problem) const {
    const csv::Cell& c = cell(row, column);
    std::vector<std::string> items;
    for (std::size_t start = 0; !c.text.empty() && start <= c.text.size();) {
        const std::size_t end = std::min(c.text.find(separator, start), c.text.size());
        items.push_back(c.text.substr(start, end - start));
        if (problem)
            if (const auto fault = problem(items.back()))
                throw InputError(table_.file + ":" + std::to_string(c.line) + ":" + std::to_string(c.column) +
                                 ": column '" + column + "': " + csv::quoted_for_message(items.back()) + " " + *fault);
        start = end + separator.size();
    }
    return items;
}

double TableReader::number(std::size_t row, const std::string& column) const {
    const csv::Cell& c = cell(row, column);
    if (c.text == "nan") return std::numeric_limits<double>::quiet_NaN();
    if (c.text == "inf") return std::numeric_limits<double>::infinity();
    if (c.text == "-inf") return -std::numeric_limits<double>::infinity();
    try {
        return csv::parse_number(c, table_.file, column);
    } catch (const csv::Error& e) {
        throw InputError(e.what());
    }
}

std::optional<double> TableReader::optional_number(std::size_t row, const std::string& column) const {
    if (cell(row, column).text.empty()) return std::nullopt;
    return number(row, column);
}

long TableReader::integer(std::size_t row, const std::string& column) const {
    try {
        return csv::parse_integer(cell(row, column), table_.file, column);
    } catch (const csv::Error& e) {
        throw InputError(e.what());
    }
}

}  // namespace tramp
