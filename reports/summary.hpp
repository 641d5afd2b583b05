// The numbers both the HTML page and the Markdown summary lead with: check totals, the worst
// discrepancy, and per case a table of every metric by engine.
#pragma once

#include "reports/run_data.hpp"
#include "tables/check_tally.hpp"

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace tramp::reports {

// tramp validate's counts (validation and regression apart, failed = FAIL and MISSING), and how
// many of the failed ones are MISSING.
struct CheckTotals {
    tramp::CheckTotals by_kind;
    int missing = 0;
    int passed() const { return by_kind.passed(); }
    int failed() const { return by_kind.failed(); }
    bool all_passed() const { return by_kind.all_passed(); }
};
CheckTotals check_totals(const std::vector<CheckRow>& checks);
// A check's numbers as every table of checks shows them: reference value, candidate value,
// difference, tolerance with its kind, difference / tolerance, reason ("—" where there is none).
std::vector<std::string> check_value_cells(const CheckRow& c);
// The line tramp validate prints (tramp::format_totals).
std::string totals_line(const CheckTotals& totals);

// The truth rows of one case (OUT/truth.csv), and its horizon: the start of its first
// unpredictable phase (s), none when every metric is predictable or the case has no truth.
std::vector<const TruthRow*> truth_of(const RunData& data, const std::string& case_name);
std::optional<double> horizon_of(const RunData& data, const std::string& case_name);

// The predictable truth of one case against every dynamic engine of metrics.csv: per metric the
// converged value, its error estimate and each engine's distance to it (relative for apex_k and
// contact_duration_k, absolute otherwise; none when the engine has no value).
struct TruthTable {
    struct Row {
        std::string metric;
        double value = 0, error_estimate = 0;
        bool relative = false;
        std::vector<std::optional<double>> distances;  // one per engine
    };
    std::vector<std::string> engines;
    std::vector<Row> rows;
    std::optional<double> horizon;
};
TruthTable truth_table(const RunData& data, const std::string& case_name);

// The check with the largest difference / tolerance, or null when no check has a difference
// (UNPREDICTABLE checks left out: their difference judges nothing); among the validation checks
// alone when one of them failed, so a regression row heads only a validation that passed.
const CheckRow* worst_check(const std::vector<CheckRow>& checks);

// Every metric of one case by engine: rows in a stable natural order (families as they first
// appear, apex_2 before apex_10), columns model, bullet, bullet_native, exact, then others, then
// the blessed baseline values as "baseline <engine>".
struct MetricTable {
    std::vector<std::string> metrics;
    std::vector<std::string> columns;
    std::map<std::pair<std::string, std::string>, double> values;  // (metric, column)
    std::optional<double> value(const std::string& metric, const std::string& column) const;
};
MetricTable metric_table(const RunData& data, const std::string& case_name, bool with_baseline);

// apex_1, apex_2, … of one case and engine, in k order, stopping at the first gap.
std::vector<double> apex_values(const RunData& data, const std::string& case_name, const std::string& engine);

// The checks of one case, in checks.csv order.
std::vector<const CheckRow*> checks_of(const RunData& data, const std::string& case_name);

// "seed_rest model, dynamic stage at t = 1.536 s: …", or "… refused before the first step: …": how
// the header names a failure.
std::string failure_line(const FailureRow& f);

// One row of the stability section: a case tagged `hard`, what its checks expect of it, what
// happened, its energy gain and how far its dt is from the largest stable dt of the stability map.
struct HardCaseRow {
    std::string case_name;
    std::string expected;  // from its checks: "passed_through = 1; max_energy_gain ≤ 0.2"
    std::string happened;  // "ran: …", "refused: …", "failed: …"
    bool as_expected = false;  // every check of the case passed and nothing else failed
    std::optional<double> energy_gain;  // max_energy_gain of the model
    std::optional<double> margin;  // dt_largest_stable / dt, from stability_map.csv
    std::optional<double> estimate_margin;  // dt_estimate / dt, from stability_map.csv
};
std::vector<HardCaseRow> hard_case_rows(const RunData& data);

// The case the engines are compared on: seed_drop when the sweep ran it, else the
// first case of work_precision.csv; with its duration from the case tables, which turns CPU
// time into CPU time per simulated second. None without a sweep or without the case's tables.
struct ComparisonCase {
    std::string name;
    double duration = 0;  // s
};
std::optional<ComparisonCase> comparison_case(const RunData& data);

}  // namespace tramp::reports
