tramp_add_test(suite_unit_tests LABEL unit
  SOURCES csv_test.cpp
          case_table_test.cpp
          metrics_test.cpp
          bench_test.cpp
          convergence_test.cpp
          sweep_test.cpp
          check_status_test.cpp
          loop_cost_test.cpp
          streaming_metrics_test.cpp
          checks_test.cpp
          parallel_test.cpp
          selection_test.cpp
          truth_test.cpp
          horizon_test.cpp
          random_scenes_test.cpp
          names_test.cpp
          output_paths_test.cpp
          relaxation_test.cpp
          xml_text_test.cpp
  LIBS tramp_suite)

# junit.xml parsed and validated by a real XML parser: libxml2 (libxml2-dev, .ci/packages.txt),
# for this test only; tramp itself writes the XML with no library.
find_package(LibXml2 REQUIRED)
tramp_add_test(suite_junit_tests LABEL unit SOURCES junit_test.cpp LIBS tramp_suite LibXml2::LibXml2)
