// The coverage of the scene features as a matrix (OUT/coverage.csv, docs/metrics.md#coverage-of-the-scene-features):
// features × judges, each cell the number of checks of that judge that judge the feature; an
// unjudged feature carries its reason. Shared by report.html and report.md.
#pragma once

#include "tables/coverage_table.hpp"
#include "tables/model_judge.hpp"

#include <array>
#include <string>
#include <vector>

namespace tramp::reports {

struct CoverageMatrixRow {
    std::string feature;
    std::size_t cases = 0;  // cases with the feature
    std::array<std::size_t, kModelJudges.size()> checks{};  // per judge, in kModelJudges order
    std::string reason;  // why no check judges it; empty when one does
    bool judged() const;
};

std::vector<CoverageMatrixRow> coverage_matrix(const std::vector<CoverageRow>& rows);

// The columns from this one on are counts.
inline constexpr std::size_t kFirstCountColumn = 2;
// feature, unjudged because, cases, one column per judge.
std::vector<std::string> coverage_matrix_header();
// The row as text: the reason (empty for a judged feature), then the counts, a blank for none.
std::vector<std::string> coverage_matrix_cells(const CoverageMatrixRow& row);

}  // namespace tramp::reports
