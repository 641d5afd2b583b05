# Report rendering (docs/README.md): SVG charts, one self-contained HTML page and a Markdown summary,
# drawn from a run's output tables alone.
add_library(tramp_reports
  svg.cpp
  ticks.cpp
  plot.cpp
  loglog.cpp
  number_format.cpp
  series_tables.cpp
  run_data.cpp
  phases.cpp
  summary.cpp
  check_groups.cpp
  chart_height.cpp
  chart_scene.cpp
  chart_checks.cpp
  chart_work_precision.cpp
  chart_engine_comparison.cpp
  chart_bench.cpp
  chart_bench_history.cpp
  chart_stability.cpp
  chart_parting.cpp
  replay.cpp
  what_broke.cpp
  html_page.cpp
  html_summary.cpp
  html_detectability.cpp
  html_checks.cpp
  html_case.cpp
  html_studies.cpp
  html_coverage.cpp
  coverage_matrix.cpp
  html_diagnosis.cpp
  markdown_report.cpp
  report.cpp
)
target_link_libraries(tramp_reports PUBLIC tramp_tables tramp_core tramp_options)
