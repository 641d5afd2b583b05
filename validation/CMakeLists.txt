# `tramp validate` (docs/cli.md): judging checks and the horizon applied to them, the validation
# pipeline, random scenes, JUnit XML, case selection, merging output folders, `tramp detect` and the
# coverage of the scene features.
add_library(tramp_validation
  checks.cpp
  horizon.cpp
  selection.cpp
  validation.cpp
  random_scenes.cpp
  junit.cpp
  merge.cpp
  detect.cpp
  coverage_features.cpp
  coverage.cpp
  consensus.cpp
  attribution.cpp
  diagnosis.cpp
  independent_checks.cpp
  independent_static_checks.cpp
  shared_runs.cpp
)
target_link_libraries(tramp_validation PUBLIC tramp_truth tramp_runs tramp_tables tramp_core tramp_options)
