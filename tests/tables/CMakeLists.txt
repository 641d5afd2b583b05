# tables/: the CSV reader, the case tables, names, output paths, check statuses, XML text, coverage.csv.
tramp_add_test(tables_unit_tests LABEL unit
  SOURCES csv_test.cpp
          case_table_test.cpp
          check_status_test.cpp
          names_test.cpp
          output_paths_test.cpp
          xml_text_test.cpp
          ratio_interval_test.cpp
          bench_tables_test.cpp
          coverage_table_test.cpp
          diagnosis_table_test.cpp
  LIBS tramp_tables)
