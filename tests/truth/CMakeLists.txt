# truth/: the convergence ladder, the converged truth and its predictable horizon.
tramp_add_test(truth_unit_tests LABEL unit
  SOURCES convergence_test.cpp
          truth_test.cpp
  LIBS tramp_truth)
