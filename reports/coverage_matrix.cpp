#include "reports/coverage_matrix.hpp"

#include <algorithm>

namespace tramp::reports {

bool CoverageMatrixRow::judged() const {
    return std::any_of(checks.begin(), checks.end(), [](std::size_t n) { return n > 0; });
}

std::vector<CoverageMatrixRow> coverage_matrix(const std::vector<CoverageRow>& rows) {
    std::vector<CoverageMatrixRow> matrix;
    for (const auto& r : rows) {
        CoverageMatrixRow m;
        m.feature = r.feature;
        m.cases = r.cases.size();
        for (const auto& id : r.judged_by) {
            // read_coverage lets only ids with a judge through.
            ++m.checks[*model_judge_column_of_id(id)];
        }
        for (const auto& why : r.reasons) (m.reason += m.reason.empty() ? "" : "; ") += why;
        matrix.push_back(std::move(m));
    }
    return matrix;
}

std::vector<std::string> coverage_matrix_header() {
    std::vector<std::string> header = {"feature", "unjudged because", "cases"};
    for (const auto judge : kModelJudges) header.emplace_back(judge);
    return header;
}

std::vector<std::string> coverage_matrix_cells(const CoverageMatrixRow& row) {
    std::vector<std::string> cells = {row.feature, row.judged() ? "" : row.reason, std::to_string(row.cases)};
    for (const std::size_t n : row.checks) cells.push_back(n > 0 ? std::to_string(n) : "");
    return cells;
}

}  // namespace tramp::reports
