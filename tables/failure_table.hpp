// OUT/failures.csv (docs/cli.md): a stage of a job that produced no metrics, and why; with the
// line that names a failure on the console and in junit.xml. Written by `tramp run`, `validate`
// and `merge` and read by `merge` and `tramp report`, here alone.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace tramp {

struct FailureRow {
    std::string case_name, engine;
    std::string stage;  // start, rest, loaded or dynamic (runs/runner.hpp)
    double time = 0;  // simulated time when it happened (s); 0 when nothing ran
    std::string message;  // one line
    bool operator==(const FailureRow&) const = default;
};

// How a failure line spells its time. The console prints it short (6 significant digits, as the
// stream does); junit.xml repeats it exactly as failures.csv holds it (csv::format_number), so
// a CI page and the table agree to the last digit.
enum class FailureTime { short_form, exact };

// "seed_rest model dynamic at t = 1.536 s: …"; " at t = … s" only when something ran (time > 0).
std::string format_failure(const FailureRow& f, FailureTime time = FailureTime::short_form);

// Columns case,engine,stage,time,message; header only when nothing failed; written atomically.
void write_failures(const std::filesystem::path& path, const std::vector<FailureRow>& rows);
// Throws InputError naming file, line and column for a missing column, a case or engine that is
// not a valid name, or a time that is not a number.
std::vector<FailureRow> read_failures(const std::filesystem::path& path);

}  // namespace tramp
