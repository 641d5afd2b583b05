#include "tables/names.hpp"

#include "core/identifier.hpp"
#include "core/input_error.hpp"
#include "tables/case_table.hpp"

#include <utility>

namespace tramp {

namespace {

std::string refusal(std::string_view kind, std::string_view name, const std::string& problem) {
    return std::string(kind) + " " + csv::quoted_for_message(name) + " is not a valid name: " + problem;
}

std::string position(const std::string& file, int line, int column) {
    return file + ":" + std::to_string(line) + ":" + std::to_string(column);
}

}  // namespace

void require_name(const csv::Cell& cell, const std::string& file, std::string_view kind) {
    if (const auto problem = identifier_problem(cell.text))
        throw InputError(position(file, cell.line, cell.column) + ": " + refusal(kind, cell.text, *problem));
}

void require_name(std::string_view name, std::string_view kind, std::string_view where) {
    if (const auto problem = identifier_problem(name))
        throw InputError(std::string(where) + ": " + refusal(kind, name, *problem));
}

UniqueNames::UniqueNames(std::string kind, bool repeats_allowed)
    : kind_(std::move(kind)), repeats_allowed_(repeats_allowed) {}

void UniqueNames::add(const csv::Cell& cell, const std::string& file) {
    const auto [it, first_time] =
        seen_.try_emplace(identifier_fold(cell.text), First{cell.text, file, cell.line, cell.column});
    if (first_time) return;
    const First& first = it->second;
    if (first.name == cell.text && repeats_allowed_) return;
    const std::string at =
        (first.file == file ? "" : first.file + ":") + std::to_string(first.line) + ":" + std::to_string(first.column);
    const std::string here = position(file, cell.line, cell.column) + ": ";
    if (first.name == cell.text)
        throw InputError(here + "duplicate " + kind_ + " " + csv::quoted_for_message(cell.text) + " (first at " + at +
                         ")");
    throw InputError(here + kind_ + " " + csv::quoted_for_message(cell.text) + " differs from " + kind_ + " " +
                     csv::quoted_for_message(first.name) + " (at " + at + ") only in letter case");
}

}  // namespace tramp
