// run_info.csv, metrics.csv, checks.csv and failures.csv: the small tables at the top of a run's folder.
#include "reports/run_data.hpp"
#include "tables/table_reader.hpp"

#include <cmath>
#include <limits>

namespace tramp::reports {

std::string CheckOutcome::id() const { return case_name + "/" + metric + "/" + reference + "/" + candidate; }

std::optional<double> CheckOutcome::ratio() const {
    if (!difference) return std::nullopt;
    if (tolerance > 0) return *difference / tolerance;
    return *difference == 0 ? 0.0 : std::numeric_limits<double>::infinity();
}

std::map<std::string, std::string> load_run_info(const std::filesystem::path& path) {
    const TableReader t(path, {"key", "value"});
    std::map<std::string, std::string> info;
    for (std::size_t i = 0; i < t.size(); ++i) info[t.text(i, "key")] = t.text(i, "value");
    return info;
}

std::vector<MetricValue> load_metric_values(const std::filesystem::path& path) {
    const TableReader t(path, {"case", "engine", "metric", "value"});
    std::vector<MetricValue> values;
    for (std::size_t i = 0; i < t.size(); ++i)
        values.push_back(
            {t.name(i, "case", "case"), t.name(i, "engine", "engine"), t.text(i, "metric"), t.number(i, "value")});
    return values;
}

std::vector<CheckOutcome> load_check_outcomes(const std::filesystem::path& path) {
    const TableReader t(path,
                        {"case", "metric", "reference", "candidate", "reference_value", "candidate_value", "difference",
                         "tolerance", "kind", "status"});
    std::vector<CheckOutcome> checks;
    for (std::size_t i = 0; i < t.size(); ++i) {
        CheckOutcome c;
        c.case_name = t.name(i, "case", "case");
        c.metric = t.text(i, "metric");
        c.reference = t.text(i, "reference");
        c.candidate = t.text(i, "candidate");
        c.reference_value = t.optional_number(i, "reference_value");
        c.candidate_value = t.optional_number(i, "candidate_value");
        c.difference = t.optional_number(i, "difference");
        c.tolerance = t.number(i, "tolerance");
        c.kind = t.word(i, "kind", parse_check_kind, "check kind (abs, rel, max)");
        c.status =
            t.word(i, "status", parse_check_status, "check status (PASS, FAIL, MISSING, UNPREDICTABLE, SKIPPED)");
        if (t.table().column("reason") >= 0) c.reason = t.text(i, "reason");
        checks.push_back(std::move(c));
    }
    return checks;
}

std::vector<FailureRecord> load_failures(const std::filesystem::path& path) {
    const TableReader t(path, {"case", "engine", "stage", "time", "message"});
    std::vector<FailureRecord> failures;
    for (std::size_t i = 0; i < t.size(); ++i)
        failures.push_back({t.name(i, "case", "case"), t.name(i, "engine", "engine"), t.text(i, "stage"),
                            t.number(i, "time"), t.text(i, "message")});
    return failures;
}

std::vector<TruthRow> load_truth(const std::filesystem::path& path) {
    const TableReader t(path,
                        {"case", "metric", "value", "error_estimate", "observed_order", "predictable", "reason",
                         "phase_begin", "horizon"});
    std::vector<TruthRow> rows;
    for (std::size_t i = 0; i < t.size(); ++i) {
        TruthRow r;
        r.case_name = t.name(i, "case", "case");
        r.metric = t.text(i, "metric");
        r.value = t.number(i, "value");
        r.error_estimate = t.number(i, "error_estimate");
        r.observed_order = t.optional_number(i, "observed_order");
        r.predictable = t.integer(i, "predictable") == 1;
        r.reason = t.text(i, "reason");
        r.phase_begin = t.optional_number(i, "phase_begin");
        r.horizon = t.number(i, "horizon");
        rows.push_back(std::move(r));
    }
    return rows;
}

}  // namespace tramp::reports
