// The coverage of the scene features as a matrix (OUT/coverage.csv, docs/metrics.md#coverage-of-the-scene-features):
// features × engines, each cell the number of checks that judge that engine on a case with the
// feature (against a source of another lineage or a stated figure), `n/a` where the feature does
// not apply to the engine; an unjudged pair carries its reason. Shared by report.html and report.md.
#pragma once

#include "tables/coverage_table.hpp"

#include <string>
#include <vector>

namespace tramp::reports {

struct CoverageCell {
    bool applies = true;
    std::size_t checks = 0;  // checks that judge the engine on the feature
};

struct CoverageMatrixRow {
    std::string feature;
    std::size_t cases = 0;  // cases with the feature, for any engine
    std::vector<CoverageCell> cells;  // per engine, in CoverageMatrix::engines' order
    std::string reason;  // "<engine>: <why>" for each applicable unjudged engine; empty when none
    bool judged() const;  // every engine it applies to judged
};

struct CoverageMatrix {
    std::vector<std::string> engines;  // in coverage.csv's order of first appearance
    std::vector<CoverageMatrixRow> rows;  // per feature, in coverage.csv's order
};

CoverageMatrix coverage_matrix(const std::vector<CoverageRow>& rows);

// The columns from this one on are counts.
inline constexpr std::size_t kFirstCountColumn = 2;
// feature, unjudged because, cases, one column per engine.
std::vector<std::string> coverage_matrix_header(const CoverageMatrix& matrix);
// The row as text: the reason (empty for a judged feature), then the counts, a blank for none,
// `n/a` where the feature does not apply.
std::vector<std::string> coverage_matrix_cells(const CoverageMatrixRow& row);

}  // namespace tramp::reports
