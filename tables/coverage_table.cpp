#include "tables/coverage_table.hpp"

#include "core/engine_names.hpp"
#include "core/identifier.hpp"
#include "tables/csv.hpp"
#include "tables/engine_judge.hpp"
#include "tables/table_reader.hpp"

namespace tramp {

namespace {

const std::vector<std::string> kColumns = {"engine", "feature", "cases", "judged_by", "reason"};
// The columns of a file written before engines had rows of their own: the model's alone.
const std::vector<std::string> kModelOnlyColumns = {"feature", "cases", "judged_by", "reason"};
// Case names and check ids hold no ';' (identifiers; a metric is one word); a reason is a sentence,
// which may hold ';', hence its own separator.
constexpr std::string_view kListSeparator = ";", kReasonSeparator = " | ";

std::optional<std::string> not_a_case(std::string_view name) {
    if (const auto problem = identifier_problem(name)) return "is not a valid case name: " + *problem;
    return std::nullopt;
}

}  // namespace

void write_coverage(const std::filesystem::path& path, const std::vector<CoverageRow>& rows) {
    std::vector<std::vector<std::string>> out;
    for (const auto& r : rows)
        out.push_back({r.engine, r.feature, csv::joined(r.cases, kListSeparator),
                       csv::joined(r.judged_by, kListSeparator), csv::joined(r.reasons, kReasonSeparator)});
    csv::write_file_atomic(path, kColumns, out);
}

std::vector<CoverageRow> read_coverage(const std::filesystem::path& path) {
    const TableReader t(path, kModelOnlyColumns);
    const bool per_engine = t.table().column("engine") >= 0;
    std::vector<CoverageRow> rows;
    for (std::size_t i = 0; i < t.size(); ++i) {
        CoverageRow r;
        r.engine = per_engine
            ? t.word(
                  i, "engine",
                  [](const std::string& name) { return is_engine(name) ? std::optional(name) : std::nullopt; },
                  "engine (" + engine_list() + ")")
            : "model";
        r.feature = t.name(i, "feature", "feature");
        r.cases = t.list(i, "cases", kListSeparator, not_a_case);
        r.judged_by = t.list(i, "judged_by", kListSeparator, [&](std::string_view id) -> std::optional<std::string> {
            if (engine_judge_of_id(r.engine, id)) return std::nullopt;
            return "is not the id of a check of " + r.engine + " against another lineage or a stated figure";
        });
        r.reasons = t.list(i, "reason", kReasonSeparator);
        rows.push_back(std::move(r));
    }
    return rows;
}

}  // namespace tramp
