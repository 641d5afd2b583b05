#include "tables/coverage_table.hpp"

#include "core/identifier.hpp"
#include "tables/csv.hpp"
#include "tables/model_judge.hpp"
#include "tables/table_reader.hpp"

namespace tramp {

namespace {

const std::vector<std::string> kColumns = {"feature", "cases", "judged_by", "reason"};
// Case names and check ids hold no ';' (identifiers; a metric is one word); a reason is a sentence,
// which may hold ';', hence its own separator.
constexpr std::string_view kListSeparator = ";", kReasonSeparator = " | ";

std::optional<std::string> not_a_case(std::string_view name) {
    if (const auto problem = identifier_problem(name)) return "is not a valid case name: " + *problem;
    return std::nullopt;
}

std::optional<std::string> not_a_judging_check(std::string_view id) {
    if (model_judge_of_id(id)) return std::nullopt;
    return std::string("is not the id of a check of the model against exact, bullet, mujoco, modal or a stated figure");
}

}  // namespace

void write_coverage(const std::filesystem::path& path, const std::vector<CoverageRow>& rows) {
    std::vector<std::vector<std::string>> out;
    for (const auto& r : rows)
        out.push_back({r.feature, csv::joined(r.cases, kListSeparator), csv::joined(r.judged_by, kListSeparator),
                       csv::joined(r.reasons, kReasonSeparator)});
    csv::write_file_atomic(path, kColumns, out);
}

std::vector<CoverageRow> read_coverage(const std::filesystem::path& path) {
    const TableReader t(path, kColumns);
    std::vector<CoverageRow> rows;
    for (std::size_t i = 0; i < t.size(); ++i) {
        CoverageRow r;
        r.feature = t.name(i, "feature", "feature");
        r.cases = t.list(i, "cases", kListSeparator, not_a_case);
        r.judged_by = t.list(i, "judged_by", kListSeparator, not_a_judging_check);
        r.reasons = t.list(i, "reason", kReasonSeparator);
        rows.push_back(std::move(r));
    }
    return rows;
}

}  // namespace tramp
