// `tramp report`: renders a run's output folder into OUT/report.html (one self-contained page:
// inline CSS and SVG, one small inline script that plays the replays, nothing fetched) and
// OUT/report.md (a summary for a CI job summary or a pull request).
#pragma once

#include "core/input_error.hpp"
#include "reports/run_data.hpp"

#include <filesystem>
#include <string>

namespace tramp::reports {

std::string render_html(const RunData& data);
std::string render_markdown(const RunData& data);

struct ReportFiles {
    std::filesystem::path html, markdown;
};

// Reads OUT (InputError when OUT/metrics.csv is missing or a table is malformed) and writes both
// files atomically, so a failed render never leaves a half-written page.
ReportFiles write_report(const std::filesystem::path& out);

}  // namespace tramp::reports
