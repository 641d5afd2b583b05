add_library(tramp_suite
  csv.cpp
  case_table.cpp
  metrics.cpp
  relaxation.cpp
  static_problem.cpp
  engine_factory.cpp
  runner.cpp
  checks.cpp
  run_info.cpp
  vtk_frames.cpp
  parallel.cpp
  convergence.cpp
  sweep.cpp
  bench.cpp
  stability_map.cpp
  validation.cpp
)
target_link_libraries(tramp_suite PUBLIC tramp_core tramp_model tramp_exact tramp_options Threads::Threads)
target_compile_definitions(tramp_suite PRIVATE TRAMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(TRAMP_WITH_BULLET)
  target_link_libraries(tramp_suite PUBLIC tramp_reference)
  target_compile_definitions(tramp_suite PRIVATE TRAMP_WITH_BULLET)
endif()
