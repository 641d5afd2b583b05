tramp_add_test(validation_tests LABEL validation
  SOURCES checks_test.cpp guard_test.cpp
  LIBS tramp_suite)
add_dependencies(validation_tests tramp)
target_compile_definitions(validation_tests PRIVATE TRAMP_EXE="$<TARGET_FILE:tramp>")
