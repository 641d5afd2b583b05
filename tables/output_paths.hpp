// The one place that builds paths under the output folder OUT. Every file tramp writes
// or a report reads under OUT goes through output_path(); no other code joins OUT with a name.
//
// The layout, for reference:
//   OUT/metrics.csv, checks.csv, truth.csv, failures.csv, run_info.csv, work_precision.csv,
//       bench.csv, bench_compare.csv, bench_history.csv, stability_map.csv, coverage.csv, junit.xml,
//       report.html, report.md, diagnosis.csv, detectability.csv
//   OUT/cases/{scenes,cases,checks,baseline}.csv        copy of the case tables used
//   OUT/<case>/<engine>/ball.csv, snapshots.csv, replay.csv, frames/ trajectories, pictures and VTK frames
//   OUT/converged/<case>/<engine>.csv, <engine>_z.csv   tramp sweep's cache of Bullet's own reference
//   OUT/converged/truth-<hash>.csv, _metrics.csv, _z.csv the converged truth's cache (truth/truth.hpp)
#pragma once

#include <filesystem>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>

namespace tramp {

// OUT joined with `parts`, one path component each, lexically normalised. Every part must be an
// identifier (core/identifier.hpp) or one of the fixed names tramp itself writes that are not
// (".tramp-write-probe"); the result must lie strictly inside OUT. Otherwise throws
// std::invalid_argument with a one-line reason naming the part, e.g.
//   "output path under 'out': part '../x' is not a valid name: it starts with '.'".
// `out` itself is the user's choice (any relative or absolute folder) and only must not be empty.
std::filesystem::path output_path(const std::filesystem::path& out, std::initializer_list<std::string_view> parts);

// The names written at the top of OUT (metrics.csv, cases, converged, report.html, ...), compared
// ignoring letter case. A case named like one of them would share its path, so the case-table
// loader refuses such a case name. A new file or folder at the top of OUT belongs in this list.
bool is_reserved_output_name(std::string_view name);

}  // namespace tramp
