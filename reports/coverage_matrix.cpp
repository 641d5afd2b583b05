#include "reports/coverage_matrix.hpp"

#include <algorithm>
#include <set>

namespace tramp::reports {

namespace {

std::size_t index_of(std::vector<std::string>& names, const std::string& name) {
    const auto at = std::find(names.begin(), names.end(), name);
    if (at != names.end()) return static_cast<std::size_t>(at - names.begin());
    names.push_back(name);
    return names.size() - 1;
}

}  // namespace

bool CoverageMatrixRow::judged() const {
    return std::all_of(cells.begin(), cells.end(), [](const CoverageCell& c) { return !c.applies || c.checks > 0; });
}

CoverageMatrix coverage_matrix(const std::vector<CoverageRow>& rows) {
    CoverageMatrix m;
    std::vector<std::string> features;
    for (const auto& r : rows) index_of(m.engines, r.engine), index_of(features, r.feature);
    std::vector<std::set<std::string>> cases(features.size());
    for (const auto& f : features) m.rows.push_back({f, 0, std::vector<CoverageCell>(m.engines.size()), ""});
    for (const auto& r : rows) {
        const std::size_t f = index_of(features, r.feature), e = index_of(m.engines, r.engine);
        CoverageMatrixRow& row = m.rows[f];
        row.cells[e] = {r.applies(), r.judged_by.size()};
        cases[f].insert(r.cases.begin(), r.cases.end());
        if (!r.applies() || !r.judged_by.empty()) continue;
        std::string why;
        for (const auto& w : r.reasons) (why += why.empty() ? "" : "; ") += w;
        (row.reason += row.reason.empty() ? "" : "; ") += r.engine + ": " + why;
    }
    for (std::size_t f = 0; f < features.size(); ++f) m.rows[f].cases = cases[f].size();
    return m;
}

std::vector<std::string> coverage_matrix_header(const CoverageMatrix& matrix) {
    std::vector<std::string> header = {"feature", "unjudged because", "cases"};
    header.insert(header.end(), matrix.engines.begin(), matrix.engines.end());
    return header;
}

std::vector<std::string> coverage_matrix_cells(const CoverageMatrixRow& row) {
    std::vector<std::string> cells = {row.feature, row.reason, std::to_string(row.cases)};
    for (const CoverageCell& c : row.cells)
        cells.push_back(!c.applies ? "n/a" : c.checks > 0 ? std::to_string(c.checks) : "");
    return cells;
}

}  // namespace tramp::reports
