# The converged truth every validation test shares: computed once into the build tree by the
# fixture validation_truth (a few seconds on a cold cache, a read when warm), then read by each
# test process, so no test row recomputes it.
add_executable(validation_truth truth_cache_main.cpp)
target_link_libraries(validation_truth PRIVATE tramp_suite tramp_options)
target_compile_definitions(validation_truth PRIVATE
  TRAMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}" TRAMP_BINARY_DIR="${PROJECT_BINARY_DIR}")
add_test(NAME validation_truth COMMAND validation_truth)
set_tests_properties(validation_truth PROPERTIES LABELS validation FIXTURES_SETUP validation_truth)

tramp_add_test(validation_tests LABEL validation
  SOURCES checks_test.cpp guard_test.cpp
  LIBS tramp_suite
  PROPERTIES FIXTURES_REQUIRED validation_truth)
add_dependencies(validation_tests tramp validation_truth)
target_compile_definitions(validation_tests PRIVATE TRAMP_EXE="$<TARGET_FILE:tramp>")

# The measurements behind the tolerances against `converged` (cases/README.md). A tool, not a
# test: `./build/release/tests/validation/derive_tolerances [--csv] [case]...`.
add_executable(derive_tolerances derive_tolerances.cpp)
target_link_libraries(derive_tolerances PRIVATE tramp_suite tramp_options)
target_compile_definitions(derive_tolerances PRIVATE
  TRAMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}" TRAMP_BINARY_DIR="${PROJECT_BINARY_DIR}")
