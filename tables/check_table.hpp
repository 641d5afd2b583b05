// checks.csv and baseline.csv (docs/tables.md): what validation asserts and the blessed metrics that
// guard model changes; and OUT/checks.csv, the judged checks (docs/cli.md).
#pragma once

#include "core/engine_names.hpp"
#include "tables/case_table.hpp"
#include "tables/check_status.hpp"

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <tuple>
#include <vector>

namespace tramp {

struct CheckSpec {
    std::string case_name;
    std::string metric;
    // exact, converged, bullet, bullet_native, mujoco, model, baseline, or a stated figure (a number)
    std::string reference;
    std::string candidate;  // the engine judged
    double tolerance = 0;
    CheckKind kind = CheckKind::abs;
    int line = 0;  // in checks.csv
    std::optional<double> stated;  // the figure, when `reference` is one
    // "seed_drop/rest_sag/exact/model": unique per row, usable as a test name.
    std::string id() const;
    // The source `reference` names (nothing for a stated figure) and the engine judged, parsed
    // into their types (core/engine_names.hpp).
    std::optional<SourceId> reference_source() const { return source_id(reference); }
    std::optional<EngineId> candidate_engine() const { return engine_id(candidate); }
};

// Whether a `reference` cell is meant as a stated figure: it begins as a number does (a digit, a
// sign or a point), where every other reference is a word.
bool is_stated_figure(std::string_view reference);

// Reads checks.csv; every case must be in `library` (when `library` holds all cases) and every
// field valid, else InputError with file, line and column.
std::vector<CheckSpec> load_checks(const std::filesystem::path& path, const CaseLibrary& library);

using BaselineKey = std::tuple<std::string, std::string, std::string>;  // case, engine, metric
using Baseline = std::map<BaselineKey, double>;

// A missing file is an empty baseline (nothing blessed yet); a malformed one is an InputError.
Baseline load_baseline(const std::filesystem::path& path);
void write_baseline(const std::filesystem::path& path, const Baseline& baseline);

struct CheckResult {
    CheckSpec spec;
    std::optional<double> reference_value, candidate_value;
    // |candidate − reference|, divided by |reference| for kind rel; for kind max how far the
    // candidate is above the reference (0 below it).
    double difference = 0;
    CheckStatus status = CheckStatus::missing;
    // Why: for MISSING, why the value is not there (the job's failure, or a note); for
    // UNPREDICTABLE, why the truth cannot vouch for it; for SKIPPED, why the engine cannot run the case.
    std::string reason;
    bool passed() const { return status == CheckStatus::pass; }
};

void write_check_results(const std::filesystem::path& path, const std::vector<CheckResult>& results);
std::string format_check_line(const CheckResult& r);

}  // namespace tramp
