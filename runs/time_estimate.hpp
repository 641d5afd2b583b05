// The CPU time a run of an engine takes, estimated before anything is built, against a stated
// limit: a run that would take longer is refused with the estimate and the largest n that fits
// (`tramp run` without `--allow-slow`), instead of running for minutes with no word (Bullet
// relaxing a 1001 × 1001 net). Each engine's cost of a node-step is in its registration row.
#pragma once

#include "core/scene.hpp"

#include <string>

namespace tramp {

// A minute of CPU: a run past it is refused unless asked for (docs/cli.md, `--allow-slow`).
inline constexpr double kSlowRunSeconds = 60;

// CPU seconds `engine` takes on the case's scene and settings, every stage it runs (the rest and
// loaded relaxations, the dynamic run); 0 for an engine with no figure (a static one, or one whose
// row states none).
double estimated_run_seconds(const std::string& engine, const Scene& scene, const RunSettings& run);

// Empty when the estimate is within `limit_seconds`; else one line: the estimate, the limit and
// the largest n (every trampoline at it) that fits.
std::string time_refusal(const std::string& engine, const Scene& scene, const RunSettings& run,
                         double limit_seconds = kSlowRunSeconds);

}  // namespace tramp
