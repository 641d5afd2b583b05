# The `tramp` command line, run as a child process (docs/cli.md). libxml2 reads junit.xml back
# (tests/support/junit_reader.hpp).
find_package(LibXml2 REQUIRED)
tramp_add_test(app_tests LABEL unit SOURCES cli_test.cpp bad_input_test.cpp failures_test.cpp merge_test.cpp progress_test.cpp
  LIBS tramp_suite LibXml2::LibXml2)
add_dependencies(app_tests tramp)
target_compile_definitions(app_tests PRIVATE TRAMP_EXE="$<TARGET_FILE:tramp>")
