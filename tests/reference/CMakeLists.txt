tramp_add_test(reference_tests LABEL unit
  SOURCES bullet_engine_test.cpp
  LIBS tramp_reference)

# The measurements behind the Bullet engines' settings and reference/README.md's tables. They
# print tables and assert nothing, so they are a tool, not tests:
# `./build/release/tests/reference/bullet_measure`. tramp_validation for the metric definitions, the
# model and the project's cases.
add_executable(bullet_measure bullet_measure.cpp)
target_link_libraries(bullet_measure PRIVATE tramp_validation tramp_reference tramp_options)
target_compile_definitions(bullet_measure PRIVATE TRAMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
