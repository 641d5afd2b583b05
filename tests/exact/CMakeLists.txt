# The model's forces and the suite's static problems are used here as independent cross-checks of
# the Newton solution (its residual under the model's own force evaluation), never by exact/.
tramp_add_test(exact_unit_tests LABEL unit
  SOURCES equilibrium_test.cpp
  LIBS tramp_exact tramp_model tramp_validation)
