// The two modes of `tramp bench` beside the plain benchmark (docs/cli.md): --against OTHER, this
// binary's model against another tramp's, and --one-repeat, the single timed figure each of
// their child processes prints.
#pragma once

#include "core/input_error.hpp"
#include "studies/bench_compare.hpp"

#include <string>

namespace tramp::app {

// Prints the comparison, writes OUT/bench_compare.csv and appends this binary's rows to
// OUT/bench_history.csv; 1 when a scene is `slower`, else 0. Throws InputError for bad input.
int run_bench_against(const std::string& out, const CompareOptions& options);

// Prints one_repeat_line of `scene`; 0.
int run_bench_one_repeat(const BenchScene& scene, long node_steps);

}  // namespace tramp::app
