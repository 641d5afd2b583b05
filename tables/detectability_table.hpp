// OUT/detectability.csv (docs/cli.md, `tramp detect`): for each physical parameter, the smallest
// relative change of the model's value alone that fails a validation check.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace tramp {

struct DetectabilityRow {
    std::string parameter;  // the column, as scenes.csv or cases.csv names it
    // The smaller of the two signs' smallest failing changes, as a positive number; none when no
    // change up to the largest probed failed a check.
    std::optional<double> smallest_relative_change;
    std::string check;  // the id of the first check that failed at that change; empty for none
};

// `parameter,smallest_relative_change,check`; a parameter nothing caught has `none` and an empty
// check. Written atomically.
void write_detectability(const std::filesystem::path& path, const std::vector<DetectabilityRow>& rows);
// InputError naming file, line and column for a malformed table.
std::vector<DetectabilityRow> read_detectability(const std::filesystem::path& path);

}  // namespace tramp
