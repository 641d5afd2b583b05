# reports/: SVG writer, ticks, charts, the HTML page and the Markdown summary (unit), `tramp
# report` run as a child process after a real `tramp validate` (unit), and the page rendered in
# headless Chromium (browser: needs chromium and imagemagick from .ci/packages.txt).
tramp_add_test(reports_unit_tests LABEL unit
  SOURCES svg_test.cpp
          ticks_test.cpp
          phases_test.cpp
          report_test.cpp
          bench_history_report_test.cpp
          coverage_report_test.cpp
          what_broke_test.cpp
          decimation_test.cpp
  LIBS tramp_reports)

tramp_add_test(reports_cli_tests LABEL unit SOURCES report_cli_test.cpp LIBS tramp_reports)
add_dependencies(reports_cli_tests tramp)
target_compile_definitions(reports_cli_tests PRIVATE TRAMP_EXE="$<TARGET_FILE:tramp>")

tramp_add_test(reports_browser_tests LABEL browser SOURCES browser_test.cpp LIBS tramp_reports)
add_dependencies(reports_browser_tests tramp)
target_compile_definitions(reports_browser_tests PRIVATE TRAMP_EXE="$<TARGET_FILE:tramp>")

# The report's link graph holds no engine (docs/README.md): checked on CMake's graph of a scratch
# configure of this source tree.
add_test(NAME Reports.LinkGraphReachesNoEngine COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/link_graph_check ${PROJECT_SOURCE_DIR})
set_tests_properties(Reports.LinkGraphReachesNoEngine PROPERTIES LABELS unit)
