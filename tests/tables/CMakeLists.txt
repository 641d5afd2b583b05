# tables/: the CSV reader, the case tables, names, output paths, check statuses, XML text, and each
# output table's rows with their writer and reader.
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
          check_table_test.cpp
          metric_table_test.cpp
          failure_table_test.cpp
          truth_table_test.cpp
          work_precision_table_test.cpp
          bench_speed_table_test.cpp
          stability_map_table_test.cpp
          replay_table_test.cpp
          drawn_nodes_test.cpp
  LIBS tramp_tables)
