# The `tramp` command line, run as a child process (docs/cli.md). libxml2 reads junit.xml back
# (tests/support/junit_reader.hpp).
find_package(LibXml2 REQUIRED)
set(app_test_sources cli_test.cpp bad_input_test.cpp failures_test.cpp merge_test.cpp progress_test.cpp
  bench_against_test.cpp coverage_test.cpp)
if(TRAMP_WITH_MUJOCO)
  list(APPEND app_test_sources skipped_test.cpp)   # a scene MuJoCo refuses: its checks are SKIPPED
endif()
if(TRAMP_WITH_MUJOCO AND TRAMP_WITH_BULLET)
  list(APPEND app_test_sources drawn_scenes_cli_test.cpp)   # scenes users draw, in every engine
endif()
tramp_add_test(app_tests LABEL unit SOURCES ${app_test_sources} LIBS tramp_validation LibXml2::LibXml2)
add_dependencies(app_tests tramp)
target_compile_definitions(app_tests PRIVATE TRAMP_EXE="$<TARGET_FILE:tramp>")
