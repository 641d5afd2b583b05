# The model's forces and the suite's static problems are used here as independent cross-checks of
# the Newton solution (its residual under the model's own force evaluation), never by exact/.
tramp_add_test(exact_unit_tests LABEL unit
  SOURCES equilibrium_test.cpp
  LIBS tramp_exact tramp_model tramp_validation)

# The measurement behind docs/metrics.md's drawn-scene stability statement: a thousand relaxations,
# so a tool, not a test: `./build/release/tests/exact/drawn_stability_measure [FROM TO]`.
add_executable(drawn_stability_measure drawn_stability_measure.cpp)
target_link_libraries(drawn_stability_measure PRIVATE tramp_exact tramp_validation)
