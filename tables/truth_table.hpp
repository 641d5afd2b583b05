// OUT/truth.csv (docs/cli.md): the converged truth of every dynamic metric of the cases validate
// judged against it, whether it is predictable, and the case's horizon. Written by `tramp
// validate` and `merge` and read by `merge` and `tramp report`, here alone.
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace tramp {

struct TruthRow {
    std::string case_name, metric;
    double value = 0;  // the metric's SI unit
    double error_estimate = 0;  // absolute, of `value`
    std::optional<double> observed_order;  // extrapolated metrics only
    bool predictable = false;
    std::string reason;  // one line: why not, or how the value was found
    std::optional<double> phase_begin;  // start of its contact or flight phase in the finest run (s)
    double horizon = 0;  // start of the case's first unpredictable phase (s); its duration if none
    // The value at h, h/2, h/4 and nudged at h/4 (value_h, value_h2, value_h4, value_nudged); none
    // when a run did not produce it or the file has no such column.
    std::array<std::optional<double>, 4> runs;
    // Engine `independent`'s value of the metric and the error it states (absolute); none where it
    // did not run the case or has no such metric, or the file has no such column.
    std::optional<double> independent, independent_error;
    bool operator==(const TruthRow&) const = default;
};

// Columns case,metric,value,error_estimate,observed_order,predictable,reason,phase_begin,horizon,
// value_h,value_h2,value_h4,value_nudged,independent,independent_error; an absent value is an
// empty cell; written atomically.
void write_truth(const std::filesystem::path& path, const std::vector<TruthRow>& rows);
// Requires the columns up to horizon (the report reads no run's value); throws InputError naming
// file, line and column for a missing column or a bad cell.
std::vector<TruthRow> read_truth(const std::filesystem::path& path);

}  // namespace tramp
