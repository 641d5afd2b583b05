add_library(tramp_suite
  csv.cpp
  names.cpp
  output_budget.cpp
  output_paths.cpp
  case_table.cpp
  metrics.cpp
  relaxation.cpp
  relaxation_ladder.cpp
  memory_estimate.cpp
  static_problem.cpp
  engine_factory.cpp
  loop_cost.cpp
  ball_csv.cpp
  runner.cpp
  check_status.cpp
  checks.cpp
  selection.cpp
  run_info.cpp
  vtk_frames.cpp
  parallel.cpp
  convergence.cpp
  sweep.cpp
  truth_run.cpp
  truth.cpp
  derived_tolerance.cpp
  random_scenes.cpp
  horizon.cpp
  bench.cpp
  stability_map.cpp
  validation.cpp
  junit.cpp
  xml_text.cpp
  merge.cpp
)
target_link_libraries(tramp_suite PUBLIC tramp_core tramp_model tramp_exact tramp_options Threads::Threads)
target_compile_definitions(tramp_suite PRIVATE TRAMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# `tramp --version` names the project version; only run_info.cpp needs it.
set_source_files_properties(run_info.cpp PROPERTIES COMPILE_DEFINITIONS TRAMP_VERSION="${PROJECT_VERSION}")
if(TRAMP_WITH_BULLET)
  target_link_libraries(tramp_suite PUBLIC tramp_reference)
  target_compile_definitions(tramp_suite PRIVATE TRAMP_WITH_BULLET)
endif()
if(TRAMP_WITH_MUJOCO)
  target_link_libraries(tramp_suite PUBLIC tramp_mujoco)
  target_compile_definitions(tramp_suite PRIVATE TRAMP_WITH_MUJOCO)
endif()
