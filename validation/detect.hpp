// `tramp detect` (docs/cli.md): how small a change of each physical parameter, in the model's
// run alone, the validation checks see. Every other engine and the converged truth keep the scene
// as written, so the answer is the suite's resolution for a defect of that size in the model.
#pragma once

#include "runs/progress.hpp"
#include "tables/detectability_table.hpp"

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace tramp {

struct DetectOptions {
    std::filesystem::path cases_dir;
    std::vector<std::string> case_names;  // empty: every case a check names
    std::vector<std::string> overrides;  // --set, as typed, acting before the probe
    int jobs = 1;
    std::filesystem::path out = "out";
    std::string command_line;  // recorded in OUT/run_info.csv
    std::string engine = "model";  // whose value each probe changes
    // The probed relative changes: decades from `largest` down to `smallest`, both signs.
    double largest = 1e-1, smallest = 1e-12;
};

// One probe: `parameter` changed by `change` (relative, signed) and the first validation check it
// failed, empty when every check passed, none when the change left the parameter's domain.
using ProbeReport =
    std::function<void(const std::string& parameter, double change, const std::optional<std::string>& check)>;

struct Detection {
    std::vector<DetectabilityRow> rows;  // one per physical parameter, in table order
    // The first validation check that fails with nothing changed: then nothing can be measured,
    // `rows` is empty and detect exits 1.
    std::string unchanged_failure;
};

// For each parameter (tables/case_table.hpp physical_parameters) and each sign, the smallest
// relative change of the probed engine's value that fails a validation check, to a factor 2
// (detect.cpp, smallest_caught; docs/cli.md); the smaller of the two signs'. A parameter whose
// value is 0 in a case is changed there by the change itself, in its own unit. Runs the unchanged
// validation first (its truth cached in OUT/converged, its tables written as validate writes
// them, so `tramp report` can draw the folder), then only the probed engine's jobs per probe.
// Writes OUT/detectability.csv.
Detection run_detect(const DetectOptions& options, Progress* progress = nullptr, const ProbeReport& report = {});

}  // namespace tramp
