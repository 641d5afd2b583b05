# The converged truth (docs/metrics.md): its runs, the convergence ladder and its predictable
# horizon, and the tolerances derived from it.
add_library(tramp_truth
  convergence.cpp
  truth_run.cpp
  truth.cpp
  derived_tolerance.cpp
)
target_link_libraries(tramp_truth PUBLIC tramp_runs tramp_tables tramp_core tramp_options)
