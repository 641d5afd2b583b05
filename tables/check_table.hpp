// checks.csv and baseline.csv (docs/tables.md): what validation asserts and the blessed metrics that
// guard model changes; and OUT/checks.csv, the judged checks (docs/cli.md).
#pragma once

#include "core/engine_names.hpp"
#include "core/input_error.hpp"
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

// "seed_drop/rest_sag/exact/model": a check's id, unique per row of checks.csv, usable as a test name.
std::string check_id(std::string_view case_name, std::string_view metric, std::string_view reference,
                     std::string_view candidate);

// A check against baseline guards regressions; every other one validates.
bool is_regression_reference(std::string_view reference);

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
    std::string id() const { return check_id(case_name, metric, reference, candidate); }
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

std::string format_check_line(const CheckResult& r);

// One row of OUT/checks.csv: a judged check as the table holds it (csv::format_number's text reads
// back as the same double, so a row read is the row written).
struct CheckRow {
    std::string case_name, metric, reference, candidate;
    // In the metric's SI unit; none when the value was not produced.
    std::optional<double> reference_value, candidate_value;
    std::optional<double> difference;  // CheckResult::difference; none for MISSING and SKIPPED
    double tolerance = 0;
    CheckKind kind = CheckKind::abs;
    CheckStatus status = CheckStatus::missing;
    // Why a MISSING value is missing, why a check is UNPREDICTABLE or SKIPPED (empty when
    // checks.csv has no reason column).
    std::string reason;
    bool passed() const { return status == CheckStatus::pass; }
    bool unpredictable() const { return status == CheckStatus::unpredictable; }
    bool skipped() const { return status == CheckStatus::skipped; }
    std::string status_text() const { return std::string(status_name(status)); }
    std::string kind_text() const { return std::string(kind_name(kind)); }
    bool regression() const { return is_regression_reference(reference); }
    std::string id() const { return check_id(case_name, metric, reference, candidate); }
    // difference / tolerance: how far into its budget the check went (> 1 fails). None when the
    // value is missing; infinite for a nonzero difference against a zero tolerance.
    std::optional<double> ratio() const;
    bool operator==(const CheckRow&) const = default;
};

CheckRow check_row(const CheckResult& result);
std::vector<CheckRow> check_rows(const std::vector<CheckResult>& results);

// Columns case,metric,reference,candidate,reference_value,candidate_value,difference,tolerance,
// kind,status,reason; a value that is not there is an empty cell; written atomically.
void write_check_rows(const std::filesystem::path& path, const std::vector<CheckRow>& rows);
// Requires every column but reason; throws InputError naming file, line and column for a missing
// column, a case that is not a valid name, a bad number, kind or status.
std::vector<CheckRow> read_check_rows(const std::filesystem::path& path);

}  // namespace tramp
