// OUT/coverage.csv (docs/cli.md): per scene feature and engine, the cases that have it and the
// checks that judge that engine on them against a source of another lineage or a stated value
// (docs/metrics.md#coverage-of-the-scene-features). Written by `tramp validate` and `tramp merge`
// and read by them and by `tramp report`, here alone.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace tramp {

// How a reason of a feature that does not apply to an engine begins (an integrator it does not
// run, a code path of another engine's own).
inline constexpr std::string_view kNotApplicable = "does not apply: ";

struct CoverageRow {
    std::string engine;  // the engine judged: "model", "bullet", "mujoco", …
    std::string feature;  // "n_not_7", "integrator_rk4", …
    std::vector<std::string> cases;  // the cases with the feature, sorted
    std::vector<std::string> judged_by;  // ids of the checks that judge it (CheckSpec::id), sorted
    // Why no check judges it, each reason once, sorted; empty when judged_by is not. A feature
    // that does not apply to the engine has one reason, beginning with kNotApplicable.
    std::vector<std::string> reasons;

    bool applies() const { return reasons.size() != 1 || !reasons.front().starts_with(kNotApplicable); }
};

// Columns engine,feature,cases,judged_by,reason: the lists joined by ';', the reasons by " | ".
void write_coverage(const std::filesystem::path& path, const std::vector<CoverageRow>& rows);
// Throws InputError naming file, line and column for a missing column, an engine that is none, a
// feature or a case that is not a valid name or a check id that does not judge the row's engine
// (tables/engine_judge.hpp). A file without `engine` (written before engines had rows of their
// own) holds the model's rows.
std::vector<CoverageRow> read_coverage(const std::filesystem::path& path);

}  // namespace tramp
