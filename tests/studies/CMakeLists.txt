# studies/: the benchmark and the dt sweep.
tramp_add_test(studies_unit_tests LABEL unit
  SOURCES bench_test.cpp
          sweep_test.cpp
          bench_compare_test.cpp
  LIBS tramp_studies)
