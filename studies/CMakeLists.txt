# The studies beside validation (docs/cli.md `tramp sweep`, `tramp bench`): the dt sweep against
# the converged truth, the speed benchmark, the stability map.
add_library(tramp_studies
  sweep.cpp
  bench.cpp
  stability_map.cpp
  child_process.cpp
  bench_compare.cpp
)
target_link_libraries(tramp_studies PUBLIC tramp_truth tramp_runs tramp_tables tramp_core tramp_options)
