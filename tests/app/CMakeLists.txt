# The `tramp` command line, run as a child process (docs/cli.md).
tramp_add_test(app_tests LABEL unit SOURCES cli_test.cpp bad_input_test.cpp failures_test.cpp LIBS tramp_suite)
add_dependencies(app_tests tramp)
target_compile_definitions(app_tests PRIVATE TRAMP_EXE="$<TARGET_FILE:tramp>")
