# truth/: the convergence ladder, the converged truth, the predictable horizon.
tramp_add_test(truth_unit_tests LABEL unit
  SOURCES convergence_test.cpp
          truth_test.cpp
          horizon_test.cpp
  LIBS tramp_truth)
