# The tables (docs/tables.md, docs/cli.md): the CSV reader and writer, the case tables, names and
# output paths, and the rows of the output tables with their writers and readers. It links `core`
# alone, so `reports` can read every table with no engine in its link graph.
add_library(tramp_tables
  csv.cpp
  names.cpp
  output_paths.cpp
  case_table.cpp
  check_status.cpp
  check_table.cpp
  metric_table.cpp
  failure_table.cpp
  truth_table.cpp
  work_precision_table.cpp
  bench_speed_table.cpp
  stability_map_table.cpp
  check_tally.cpp
  xml_text.cpp
  table_reader.cpp
  ratio_interval.cpp
  bench_tables.cpp
  detectability_table.cpp
  engine_judge.cpp
  coverage_table.cpp
  physical_parameters.cpp
  diagnosis_table.cpp
  drawn_nodes.cpp
  replay_table.cpp
)
target_link_libraries(tramp_tables PUBLIC tramp_core tramp_options)
