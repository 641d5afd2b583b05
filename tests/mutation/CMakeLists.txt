# The mutation harness (tests/mutation/README.md). mutation_score reads one mutant's checks.csv
# with the project's reader; tests/mutation/run builds it in its scratch copy beside tramp.
add_executable(mutation_score mutation_score.cpp)
target_link_libraries(mutation_score PRIVATE tramp_tables tramp_options)

# The harness refuses a mutant table whose `find` is not exactly once in its file: bad input,
# found before anything is built, so this test costs no build (label unit).
add_test(NAME Mutation.RefusesAFindThatIsNotUnique
  COMMAND ${PROJECT_SOURCE_DIR}/tests/mutation/harness_test refuses-bad-table ${PROJECT_BINARY_DIR}/mutation-bad-table)
set_tests_properties(Mutation.RefusesAFindThatIsNotUnique PROPERTIES LABELS unit)

# Two mutants through the whole harness: a scratch copy, its unmutated validation, a mutant the
# validation kills (net_weight_low) and a second (ball_kinetic_energy_low, whatever its verdict),
# each in a .cpp with few dependents. Label mutation: the release workflow runs it, the sanitize one
# (label unit) does not. The timeout: the scratch build took 4 min on 2 idle cores and 11 min under
# a load of 8 without ccache (23 s with it), each mutant 30-40 s; 1800 s trips only on a hang.
add_test(NAME Mutation.SmokeKillsTheNetWeightMutant
  COMMAND ${PROJECT_SOURCE_DIR}/tests/mutation/harness_test smoke ${PROJECT_BINARY_DIR}/mutation-smoke)
set_tests_properties(Mutation.SmokeKillsTheNetWeightMutant PROPERTIES LABELS mutation TIMEOUT 1800)

# Whether a mutant listed as equivalent changed any metric: the measured half of its argument
# (tests/mutation/README.md, "Equivalent mutants"); tests/mutation/run builds it beside tramp.
add_executable(metric_change metric_change.cpp)
target_link_libraries(metric_change PRIVATE tramp_tables tramp_core)
add_test(NAME Mutation.MetricChangeNamesTheFirstChangedValue
  COMMAND ${PROJECT_SOURCE_DIR}/tests/mutation/harness_test metric-change ${PROJECT_BINARY_DIR}/mutation-metric-change $<TARGET_FILE:metric_change>)
set_tests_properties(Mutation.MetricChangeNamesTheFirstChangedValue PROPERTIES LABELS unit)
