# Engine `independent` on scenes whose answer is derived by hand, its error against a finer run,
# and the proof that it shares no code of physics or observation with the other engines.
tramp_add_test(independent_unit_tests LABEL unit
  SOURCES independent_physics_test.cpp independent_error_test.cpp independent_static_test.cpp
  LIBS tramp_independent)
# Its archive calls no function of ours but its own (no core/ code: only core's data headers).
add_test(NAME Independent.CallsNoCodeOutsideItsFolder
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/symbol_check $<TARGET_FILE:tramp_independent>)
set_tests_properties(Independent.CallsNoCodeOutsideItsFolder PROPERTIES LABELS unit)
# CMake's own target graph: tramp_independent reaches tramp_core, Eigen and Boost's headers alone.
add_test(NAME Independent.LinkGraphReachesCoreAlone
  COMMAND ${PROJECT_SOURCE_DIR}/tests/reports/link_graph_check ${PROJECT_SOURCE_DIR} tramp_independent
          tramp_core tramp_core tramp_options Eigen3::Eigen Boost::headers)
set_tests_properties(Independent.LinkGraphReachesCoreAlone PROPERTIES LABELS unit)
# The measurement behind the static cost rule of docs/engines.md (`independent`): every case's static
# problems relaxed, so a tool, not a test: `./build/release/tests/independent/static_cost_measure`.
add_executable(static_cost_measure static_cost_measure.cpp)
target_link_libraries(static_cost_measure PRIVATE tramp_independent tramp_tables)
