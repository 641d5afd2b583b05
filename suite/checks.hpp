// checks.csv and baseline.csv (docs/tables.md): what validation asserts, and the blessed metrics that
// guard model changes.
#pragma once

#include "suite/case_table.hpp"
#include "suite/runner.hpp"

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

namespace tramp {

struct CheckSpec {
    std::string case_name;
    std::string metric;
    std::string reference;   // exact, converged, bullet, bullet_native, mujoco, model, baseline
    std::string candidate;   // the engine judged
    double tolerance = 0;
    std::string kind;        // abs or rel
    int line = 0;            // in checks.csv
    // "seed_drop/rest_sag/exact/model": unique per row, usable as a test name.
    std::string id() const;
};

// Reads checks.csv; every case must be in `library` (when `library` holds all cases) and every
// field valid, else InputError with file, line and column.
std::vector<CheckSpec> load_checks(const std::filesystem::path& path, const CaseLibrary& library);

using BaselineKey = std::tuple<std::string, std::string, std::string>;   // case, engine, metric
using Baseline = std::map<BaselineKey, double>;

// A missing file is an empty baseline (nothing blessed yet); a malformed one is an InputError.
Baseline load_baseline(const std::filesystem::path& path);
void write_baseline(const std::filesystem::path& path, const Baseline& baseline);
// Every metric of `results` except cpu_seconds, which no machine reproduces.
void bless(Baseline& baseline, const std::vector<EngineResult>& results);

struct CheckResult {
    CheckSpec spec;
    std::optional<double> reference_value, candidate_value;
    double difference = 0;   // |candidate − reference|, divided by |reference| for kind rel
    bool pass = false;
    std::string status;      // PASS, FAIL, MISSING (a value that was not produced fails), or
                             // UNPREDICTABLE (suite/horizon.hpp: beyond the horizon, never passes)
    std::string reason;      // why, for UNPREDICTABLE
};

// Engines that must run for these checks on case `name` (not `baseline` or `converged`, which
// are no engines).
std::vector<std::string> engines_needed(const std::vector<CheckSpec>& checks, const std::string& name);

CheckResult evaluate_check(const CheckSpec& check, const std::vector<EngineResult>& results, const Baseline& baseline);

void write_check_results(const std::filesystem::path& path, const std::vector<CheckResult>& results);
std::string format_check_line(const CheckResult& r);

}  // namespace tramp
