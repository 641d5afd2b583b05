#include "tables/check_table.hpp"

#include "core/input_error.hpp"
#include "tables/csv.hpp"
#include "tables/table_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>

namespace tramp {

namespace {

std::string at(const std::string& file, const csv::Cell& cell) {
    return file + ":" + std::to_string(cell.line) + ":" + std::to_string(cell.column);
}

// Exactly these columns, in any order.
void require_columns(const csv::Table& table, const std::vector<std::string>& columns) {
    for (const auto& cell : table.header)
        if (std::find(columns.begin(), columns.end(), cell.text) == columns.end())
            throw InputError(at(table.file, cell) + ": unknown column " + csv::quoted_for_message(cell.text) + "");
    for (const auto& name : columns)
        if (table.column(name) < 0)
            throw InputError(table.file + ":" + std::to_string(table.header.front().line) +
                             ":1: missing required column " + csv::quoted_for_message(name) + "");
}

const csv::Cell& cell(const csv::Table& table, const csv::Row& row, const std::string& column) {
    const csv::Cell& c = row.cells[table.column(column)];
    if (c.text.empty())
        throw InputError(at(table.file, c) + ": column " + csv::quoted_for_message(column) + " is required");
    return c;
}

// Refuses a cell that is not `known`, naming what `list` allows.
void require_known(const csv::Table& table, const csv::Cell& c, const std::string& column, bool known,
                   const std::string& list) {
    if (known) return;
    throw InputError(at(table.file, c) + ": column " + csv::quoted_for_message(column) + ": " +
                     csv::quoted_for_message(c.text) + " is not one of " + list);
}

void require_one_of(const csv::Table& table, const csv::Cell& c, const std::string& column,
                    const std::vector<std::string>& allowed) {
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
    require_known(table, c, column, std::find(allowed.begin(), allowed.end(), c.text) != allowed.end(), list);
}

const std::vector<std::string> kResultColumns = {
    "case",       "metric",    "reference", "candidate", "reference_value", "candidate_value",
    "difference", "tolerance", "kind",      "status",    "reason"};

// A difference exists only where both values do.
// A check fails without a difference when one side has no value (exact found no equilibrium).
bool has_difference(const CheckResult& r) {
    return r.reference_value && r.candidate_value && r.status != CheckStatus::skipped;
}

}  // namespace

bool is_stated_figure(std::string_view reference) {
    return !reference.empty() &&
        (std::isdigit(static_cast<unsigned char>(reference[0])) || reference[0] == '-' || reference[0] == '+' ||
         reference[0] == '.');
}

std::string check_id(std::string_view case_name, std::string_view metric, std::string_view reference,
                     std::string_view candidate) {
    std::string id(case_name);
    for (const std::string_view part : {metric, reference, candidate}) (id += "/") += part;
    return id;
}

bool is_regression_reference(std::string_view reference) { return source_id(reference) == SourceId::baseline; }

std::vector<CheckSpec> load_checks(const std::filesystem::path& path, const CaseLibrary& library) {
    const csv::Table table = csv::read_file(path);
    require_columns(table, {"case", "metric", "reference", "candidate", "tolerance", "kind"});
    std::vector<CheckSpec> checks;
    std::set<std::string> ids;
    for (const auto& row : table.rows) {
        CheckSpec c;
        c.line = row.line;
        const csv::Cell& name = cell(table, row, "case");
        c.case_name = name.text;
        bool known = false;
        for (const auto& spec : library.cases) known = known || spec.name == c.case_name;
        if (!known)
            throw InputError(at(table.file, name) + ": unknown case " + csv::quoted_for_message(c.case_name) + "");
        c.metric = cell(table, row, "metric").text;
        const csv::Cell& reference = cell(table, row, "reference");
        c.reference = reference.text;
        if (is_stated_figure(reference.text)) {
            try {
                c.stated = csv::parse_number(reference, table.file, "reference");
            } catch (const csv::Error&) {
                throw InputError(at(table.file, reference) +
                                 ": column 'reference': " + csv::quoted_for_message(reference.text) +
                                 " is neither an engine, converged, baseline nor a finite number");
            }
        } else {
            require_known(table, reference, "reference", source_id(reference.text).has_value(), source_list());
        }
        const csv::Cell& candidate = cell(table, row, "candidate");
        require_known(table, candidate, "candidate", is_engine(candidate.text), engine_list());
        c.candidate = candidate.text;
        const csv::Cell& tolerance = cell(table, row, "tolerance");
        c.tolerance = csv::parse_number(tolerance, table.file, "tolerance");
        if (c.tolerance < 0) throw InputError(at(table.file, tolerance) + ": column 'tolerance' must be >= 0");
        const csv::Cell& kind = cell(table, row, "kind");
        require_one_of(table, kind, "kind", {"abs", "rel", "max"});
        c.kind = *parse_check_kind(kind.text);
        if (c.kind == CheckKind::rel && c.stated && *c.stated == 0)
            throw InputError(at(table.file, reference) +
                             ": column 'reference': a relative check needs a figure other than 0");
        if (!ids.insert(c.id()).second) throw InputError(at(table.file, name) + ": duplicate check " + c.id());
        checks.push_back(c);
    }
    return checks;
}

Baseline load_baseline(const std::filesystem::path& path) {
    Baseline baseline;
    if (!std::filesystem::exists(path)) return baseline;
    const csv::Table table = csv::read_file(path);
    require_columns(table, {"case", "engine", "metric", "value"});
    for (const auto& row : table.rows) {
        const BaselineKey key{cell(table, row, "case").text, cell(table, row, "engine").text,
                              cell(table, row, "metric").text};
        const csv::Cell& value = cell(table, row, "value");
        if (!baseline.emplace(key, csv::parse_number(value, table.file, "value")).second)
            throw InputError(at(table.file, value) + ": duplicate baseline row");
    }
    return baseline;
}

void write_baseline(const std::filesystem::path& path, const Baseline& baseline) {
    std::vector<std::vector<std::string>> rows;
    for (const auto& [key, value] : baseline)
        rows.push_back({std::get<0>(key), std::get<1>(key), std::get<2>(key), csv::format_number(value)});
    csv::write_file_atomic(path, {"case", "engine", "metric", "value"}, rows);
}

std::optional<double> CheckRow::ratio() const {
    if (!difference) return std::nullopt;
    if (tolerance > 0) return *difference / tolerance;
    return *difference == 0 ? 0.0 : std::numeric_limits<double>::infinity();
}

CheckRow check_row(const CheckResult& r) {
    return {r.spec.case_name,
            r.spec.metric,
            r.spec.reference,
            r.spec.candidate,
            r.reference_value,
            r.candidate_value,
            has_difference(r) ? std::optional(r.difference) : std::nullopt,
            r.spec.tolerance,
            r.spec.kind,
            r.status,
            r.reason};
}

std::vector<CheckRow> check_rows(const std::vector<CheckResult>& results) {
    std::vector<CheckRow> rows;
    for (const auto& r : results) rows.push_back(check_row(r));
    return rows;
}

void write_check_rows(const std::filesystem::path& path, const std::vector<CheckRow>& rows) {
    std::vector<std::vector<std::string>> out;
    auto number = [](const std::optional<double>& v) { return v ? csv::format_number(*v) : std::string(); };
    for (const auto& r : rows)
        out.push_back({r.case_name, r.metric, r.reference, r.candidate, number(r.reference_value),
                       number(r.candidate_value), number(r.difference), csv::format_number(r.tolerance), r.kind_text(),
                       r.status_text(), r.reason});
    csv::write_file_atomic(path, kResultColumns, out);
}

std::vector<CheckRow> read_check_rows(const std::filesystem::path& path) {
    const TableReader t(path, {kResultColumns.begin(), kResultColumns.end() - 1});  // all but reason
    const bool with_reason = t.table().column("reason") >= 0;
    std::vector<CheckRow> rows;
    for (std::size_t i = 0; i < t.size(); ++i) {
        CheckRow c;
        c.case_name = t.name(i, "case", "case");
        c.metric = t.text(i, "metric");
        c.reference = t.text(i, "reference");
        c.candidate = t.text(i, "candidate");
        c.reference_value = t.optional_number(i, "reference_value");
        c.candidate_value = t.optional_number(i, "candidate_value");
        c.difference = t.optional_number(i, "difference");
        c.tolerance = t.number(i, "tolerance");
        c.kind = t.word(i, "kind", parse_check_kind, "check kind (abs, rel, max)");
        c.status =
            t.word(i, "status", parse_check_status, "check status (PASS, FAIL, MISSING, UNPREDICTABLE, SKIPPED)");
        if (with_reason) c.reason = t.text(i, "reason");
        rows.push_back(std::move(c));
    }
    return rows;
}

std::string format_check_line(const CheckResult& r) {
    std::ostringstream line;
    auto number = [](const std::optional<double>& v) { return v ? csv::format_number(*v) : std::string("-"); };
    // A missing value fails like any other: the line says FAIL and why.
    line << status_name(r.status == CheckStatus::missing ? CheckStatus::fail : r.status) << "  " << r.spec.case_name
         << "  " << r.spec.metric << "  " << r.spec.reference << " -> " << r.spec.candidate << "  reference "
         << number(r.reference_value) << "  candidate " << number(r.candidate_value) << "  difference "
         << (has_difference(r) ? csv::format_number(r.difference) : "missing") << "  tolerance "
         << csv::format_number(r.spec.tolerance) << " (" << kind_name(r.spec.kind) << ")";
    if (!r.reason.empty()) line << (r.status == CheckStatus::missing ? "  because " : "  ") << r.reason;
    return line.str();
}

}  // namespace tramp
