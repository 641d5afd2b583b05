// OUT/coverage.csv (docs/cli.md): per scene feature, the cases that have it and the checks that
// judge the model on them against independent code or a stated value
// (docs/metrics.md#coverage-of-the-scene-features). Written by `tramp validate` and `tramp merge`
// and read by them and by `tramp report`, here alone.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace tramp {

struct CoverageRow {
    std::string feature;  // "n_not_7", "integrator_rk4", …
    std::vector<std::string> cases;  // the cases with the feature, sorted
    std::vector<std::string> judged_by;  // ids of the checks that judge it (CheckSpec::id), sorted
    // Why no check judges it, each reason once, sorted; empty when judged_by is not.
    std::vector<std::string> reasons;
};

// Columns feature,cases,judged_by,reason: the lists joined by ';', the reasons by " | ".
void write_coverage(const std::filesystem::path& path, const std::vector<CoverageRow>& rows);
// Throws InputError naming file, line and column for a missing column, a feature or a case
// that is not a valid name or a check id that does not judge the model (tables/model_judge.hpp).
std::vector<CoverageRow> read_coverage(const std::filesystem::path& path);

}  // namespace tramp
