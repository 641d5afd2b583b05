include(GoogleTest)

# tramp_add_test(<target> LABEL <label> SOURCES <files...> LIBS <targets...>
#                [PROPERTIES <ctest properties...>] [DISCOVERY_MODE POST_BUILD|PRE_TEST])
# One executable per group; every GoogleTest case becomes its own ctest test carrying the label
# (and the extra properties, e.g. FIXTURES_REQUIRED).
function(tramp_add_test target)
  cmake_parse_arguments(ARG "" "LABEL;DISCOVERY_MODE" "SOURCES;LIBS;PROPERTIES" ${ARGN})
  if(NOT ARG_DISCOVERY_MODE)
    set(ARG_DISCOVERY_MODE POST_BUILD)
  endif()
  add_executable(${target} ${ARG_SOURCES})
  target_link_libraries(${target} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main tramp_options)
  target_compile_definitions(${target} PRIVATE
    TRAMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    TRAMP_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${target}
    PROPERTIES LABELS ${ARG_LABEL} ${ARG_PROPERTIES}
    DISCOVERY_TIMEOUT 60
    DISCOVERY_MODE ${ARG_DISCOVERY_MODE})
endfunction()

add_subdirectory(core)
add_subdirectory(model)
add_subdirectory(exact)
add_subdirectory(modal)
add_subdirectory(tables)
add_subdirectory(runs)
add_subdirectory(truth)
add_subdirectory(studies)
if(TRAMP_WITH_BULLET)
  add_subdirectory(reference)
endif()
if(TRAMP_WITH_MUJOCO)
  add_subdirectory(mujoco)
endif()
add_subdirectory(app)
add_subdirectory(reports)
add_subdirectory(validation)
add_subdirectory(stability)
add_subdirectory(bench)
add_subdirectory(mutation)

# One style for all files (.clang-format), checked by the clang-format Debian 12 ships (14: another
# major version formats some constructs differently, so the check names the version it trusts).
find_program(TRAMP_CLANG_FORMAT NAMES clang-format-14 clang-format REQUIRED)
add_test(NAME Format.EveryFileMatchesClangFormat COMMAND ${PROJECT_SOURCE_DIR}/tests/format/check ${TRAMP_CLANG_FORMAT})
set_tests_properties(Format.EveryFileMatchesClangFormat PROPERTIES LABELS unit)
