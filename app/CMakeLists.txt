add_executable(tramp
  main.cpp
  case_selection.cpp
  numeric_flag.cpp
  run_command.cpp
  validate_command.cpp
  sweep_command.cpp
  bench_command.cpp
  bench_against_command.cpp
  report_command.cpp
  merge_command.cpp
  detect_command.cpp
  progress.cpp
)
target_link_libraries(tramp PRIVATE tramp_validation tramp_studies tramp_reports CLI11::CLI11)
target_compile_definitions(tramp PRIVATE TRAMP_DEFAULT_CASES_DIR="${PROJECT_SOURCE_DIR}/cases")
