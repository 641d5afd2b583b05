# validation/: judging checks, case selection, random scenes (unit); junit.xml parsed and validated
# by a real XML parser: libxml2 (libxml2-dev, .ci/packages.txt), for this test only; tramp itself
# writes the XML with no library.
tramp_add_test(validation_unit_tests LABEL unit
  SOURCES checks_test.cpp
          horizon_test.cpp
          selection_test.cpp
          random_scenes_test.cpp
          detect_test.cpp
          coverage_test.cpp
          consensus_test.cpp
          attribution_test.cpp
          independent_checks_test.cpp
          independent_static_checks_test.cpp
          shared_runs_test.cpp
  LIBS tramp_validation tramp_model)
find_package(LibXml2 REQUIRED)
tramp_add_test(validation_junit_tests LABEL unit SOURCES junit_test.cpp LIBS tramp_validation LibXml2::LibXml2)

# What every validation test judges is computed once, by the fixture validation_run: every engine
# cases/checks.csv names, on every case it checks, and the converged truth (cached in the build
# tree, a read when warm), written as OUT/metrics.csv into build/…/validation_run. Each test then
# reads those values and judges its one row, so no row reruns an engine or the truth.
add_executable(validation_run validation_run_main.cpp)
target_link_libraries(validation_run PRIVATE tramp_validation tramp_options)
target_compile_definitions(validation_run PRIVATE
  TRAMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}" TRAMP_BINARY_DIR="${PROJECT_BINARY_DIR}")
add_test(NAME validation_run COMMAND validation_run)
set_tests_properties(validation_run PROPERTIES LABELS validation FIXTURES_SETUP validation_run)

# Discovered when ctest runs (PRE_TEST), not when the executable is linked, so an edit of
# cases/checks.csv gives its rows as tests without a rebuild.
tramp_add_test(validation_tests LABEL validation
  SOURCES case_checks_test.cpp guard_test.cpp random_test.cpp diagnosis_test.cpp
  LIBS tramp_validation
  PROPERTIES FIXTURES_REQUIRED validation_run
  DISCOVERY_MODE PRE_TEST)
add_dependencies(validation_tests tramp validation_run)
target_compile_definitions(validation_tests PRIVATE TRAMP_EXE="$<TARGET_FILE:tramp>")

# The measurements behind the tolerances against `converged` (cases/README.md). A tool, not a
# test: `./build/release/tests/validation/derive_tolerances [--csv] [case]...`.
add_executable(derive_tolerances derive_tolerances.cpp)
target_link_libraries(derive_tolerances PRIVATE tramp_validation tramp_options)
target_compile_definitions(derive_tolerances PRIVATE
  TRAMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}" TRAMP_BINARY_DIR="${PROJECT_BINARY_DIR}")

# Drawn loaded scenes: every one settles in model, bullet and mujoco at the exact equilibrium
# (label validation: the sanitizer build, which runs label unit, skips its minutes of relaxation).
tramp_add_test(drawn_scenes_tests LABEL validation SOURCES drawn_scenes_test.cpp LIBS tramp_validation tramp_model)
