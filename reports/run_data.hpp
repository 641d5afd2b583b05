// Everything a report shows, read from a run's output folder alone (docs/README.md: reports/ renders
// from the suite's tables, never by running an engine). Optional files that are absent leave
// their part empty; a required file that is absent or malformed is an InputError naming it.
#pragma once

#include "core/engine_names.hpp"
#include "core/scene.hpp"
#include "tables/detectability_table.hpp"
#include "tables/bench_tables.hpp"
#include "tables/case_table.hpp"
#include "tables/check_status.hpp"
#include "tables/coverage_table.hpp"
#include "tables/diagnosis_table.hpp"

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace tramp::reports {

struct MetricValue {
    std::string case_name, engine, metric;
    double value = 0;
};

// One row of OUT/checks.csv.
struct CheckOutcome {
    std::string case_name, metric, reference, candidate;
    std::optional<double> reference_value, candidate_value, difference;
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
    // A check against baseline guards regressions; every other one validates (validation/horizon.hpp).
    bool regression() const { return source_id(reference) == SourceId::baseline; }
    // "seed_drop/rest_sag/exact/model", as the suite names a check.
    std::string id() const;
    // difference / tolerance: how far into its budget the check went (> 1 fails). None when the
    // value is missing; infinite for a nonzero difference against a zero tolerance.
    std::optional<double> ratio() const;
};

// OUT/<case>/<engine>/ball.csv, column by column.
struct BallSeries {
    std::vector<double> t, x, y, z;
    std::vector<int> contacts;
    std::vector<double> energy;
    bool empty() const { return t.empty(); }
};

// One moment of OUT/<case>/<engine>/snapshots.csv: every node (global index) and the ball.
struct SceneFrame {
    double time = 0;
    std::vector<Vec3> nodes;
    Vec3 ball = Vec3::Zero();
};

struct EngineRun {
    std::string engine;
    BallSeries ball;
    std::vector<SceneFrame> frames;  // empty when snapshots.csv is absent (very large nets)
};

struct CaseData {
    std::string name;
    std::optional<CaseSpec> spec;  // from OUT/cases, when the tables were copied there
    std::vector<EngineRun> runs;  // dynamic runs found on disk: model, bullet, bullet_native, then others
};

// One row of OUT/truth.csv: the converged truth of a dynamic metric and whether it is predictable.
struct TruthRow {
    std::string case_name, metric;
    double value = 0, error_estimate = 0;
    std::optional<double> observed_order, phase_begin;
    bool predictable = false;
    std::string reason;
    double horizon = 0;  // start of the case's first unpredictable phase (s); its duration if none
};

struct WorkPrecisionPoint {
    std::string case_name, engine, integrator, metric;
    double dt = 0, cpu_seconds = 0, error = 0;
};

struct BenchPoint {
    std::string engine, integrator;
    long n = 0, threads = 0, contact = 0, steps = 0;
    double seconds = 0, node_steps_per_second = 0;
};

struct StabilityPoint {
    std::string case_name, integrator;
    double contact_stiffness = 0, dt_estimate = 0, dt_largest_stable = 0;
    double dt = 0;  // the case's own dt (s); 0 in maps older than the column
    bool capped = false;  // still stable at the largest dt tried: dt_largest_stable is a lower bound
    // dt_largest_stable / dt_estimate: above 1 the estimate is safe, and by how much it is loose.
    double ratio() const { return dt_estimate > 0 ? dt_largest_stable / dt_estimate : 0; }
};

// One row of OUT/failures.csv: a stage of a job that produced no metrics, and why.
struct FailureRecord {
    std::string case_name, engine, stage;
    double time = 0;  // s of simulated time; 0 when nothing ran
    std::string message;
};

struct RunData {
    std::filesystem::path out;
    std::map<std::string, std::string> info;  // OUT/run_info.csv
    std::vector<MetricValue> metrics;  // OUT/metrics.csv (required)
    std::optional<std::vector<CheckOutcome>> checks;  // OUT/checks.csv, written by validate only
    std::vector<FailureRecord> failures;  // OUT/failures.csv (absent: none recorded)
    std::vector<MetricValue> baseline;  // OUT/cases/baseline.csv
    std::vector<TruthRow> truth;  // OUT/truth.csv, written by validate
    std::vector<CoverageRow> coverage;  // OUT/coverage.csv, written by validate
    std::vector<DiagnosisRow> diagnosis;  // OUT/diagnosis.csv, written by validate: what broke
    std::vector<CaseData> cases;  // every case with a result, cases.csv order first
    std::vector<WorkPrecisionPoint> work_precision;
    std::vector<BenchPoint> bench;
    std::vector<BenchCompareRow> bench_compare;  // OUT/bench_compare.csv, tramp bench --against
    std::vector<BenchHistoryRow> bench_history;  // OUT/bench_history.csv, tramp bench --against
    std::vector<StabilityPoint> stability;
    std::vector<DetectabilityRow> detectability;  // OUT/detectability.csv, tramp detect

    // Whether a study table (sweep's, bench's, the stability map) is in OUT.
    bool has_studies() const {
        return !work_precision.empty() || !bench.empty() || !bench_compare.empty() || !bench_history.empty() ||
            !stability.empty();
    }

    // run_info value, or `fallback` when the key or the file is missing.
    std::string info_value(const std::string& key, const std::string& fallback = "unknown") const;
};

RunData load_run(const std::filesystem::path& out);

// The parts of load_run, one file each.
std::map<std::string, std::string> load_run_info(const std::filesystem::path& path);
std::vector<MetricValue> load_metric_values(const std::filesystem::path& path);
std::vector<CheckOutcome> load_check_outcomes(const std::filesystem::path& path);
std::vector<TruthRow> load_truth(const std::filesystem::path& path);
std::vector<FailureRecord> load_failures(const std::filesystem::path& path);
BallSeries load_ball(const std::filesystem::path& path);
std::vector<SceneFrame> load_snapshots(const std::filesystem::path& path);
std::vector<WorkPrecisionPoint> load_work_precision(const std::filesystem::path& path);
std::vector<BenchPoint> load_bench(const std::filesystem::path& path);
std::vector<StabilityPoint> load_stability(const std::filesystem::path& path);

}  // namespace tramp::reports
