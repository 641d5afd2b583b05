// Everything a report shows, read from a run's output folder alone (docs/README.md: reports/ renders
// from the suite's tables, never by running an engine). Optional files that are absent leave
// their part empty; a required file that is absent or malformed is an InputError naming it.
#pragma once

#include "core/input_error.hpp"
#include "core/scene.hpp"
#include "tables/bench_speed_table.hpp"
#include "tables/bench_tables.hpp"
#include "tables/case_table.hpp"
#include "tables/check_table.hpp"
#include "tables/coverage_table.hpp"
#include "tables/detectability_table.hpp"
#include "tables/diagnosis_table.hpp"
#include "tables/failure_table.hpp"
#include "tables/metric_table.hpp"
#include "tables/stability_map_table.hpp"
#include "tables/truth_table.hpp"
#include "tables/work_precision_table.hpp"

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace tramp::reports {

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

// One moment of OUT/<case>/<engine>/replay.csv: the drawn nodes (tables/drawn_nodes.hpp) and the ball.
struct ReplayFrame {
    double time = 0;  // s
    std::vector<int> nodes;  // global indices, as the file lists them
    std::vector<Vec3> positions;  // of `nodes` (m)
    Vec3 ball = Vec3::Zero();  // m
};

struct EngineRun {
    std::string engine;
    BallSeries ball;
    std::vector<SceneFrame> frames;  // empty when snapshots.csv is absent (very large nets)
    std::vector<ReplayFrame> replay;  // empty when replay.csv is absent (no ball)
};

struct CaseData {
    std::string name;
    std::optional<CaseSpec> spec;  // from OUT/cases, when the tables were copied there
    std::vector<EngineRun> runs;  // dynamic runs found on disk: model, bullet, bullet_native, then others
};

struct RunData {
    std::filesystem::path out;
    std::map<std::string, std::string> info;  // OUT/run_info.csv
    std::vector<MetricRow> metrics;  // OUT/metrics.csv (required)
    std::optional<std::vector<CheckRow>> checks;  // OUT/checks.csv, written by validate only
    std::vector<FailureRow> failures;  // OUT/failures.csv (absent: none recorded)
    std::vector<MetricRow> baseline;  // OUT/cases/baseline.csv
    std::vector<TruthRow> truth;  // OUT/truth.csv, written by validate
    std::vector<CoverageRow> coverage;  // OUT/coverage.csv, written by validate
    std::vector<DiagnosisRow> diagnosis;  // OUT/diagnosis.csv, written by validate: what broke
    std::vector<CaseData> cases;  // every case with a result, cases.csv order first
    std::vector<WorkPrecisionRow> work_precision;  // OUT/work_precision.csv, tramp sweep
    std::vector<BenchRow> bench;  // OUT/bench.csv, tramp bench
    std::vector<BenchCompareRow> bench_compare;  // OUT/bench_compare.csv, tramp bench --against
    std::vector<BenchHistoryRow> bench_history;  // OUT/bench_history.csv, tramp bench --against
    std::vector<StabilityRow> stability;  // OUT/stability_map.csv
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

// The parts of load_run the tables library does not read (the row tables are read by their
// readers in tables/), one file each.
std::map<std::string, std::string> load_run_info(const std::filesystem::path& path);
BallSeries load_ball(const std::filesystem::path& path);
std::vector<SceneFrame> load_snapshots(const std::filesystem::path& path);
std::vector<ReplayFrame> load_replay(const std::filesystem::path& path);

}  // namespace tramp::reports
