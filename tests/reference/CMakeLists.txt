tramp_add_test(reference_tests LABEL unit
  SOURCES bullet_engine_test.cpp
  LIBS tramp_reference)

# The measurements behind BulletSettings' defaults and reference/README.md. They print tables and
# assert nothing about speed, so they are a tool, not tests: `./build/release/tests/reference/bullet_measure`.
add_executable(bullet_measure bullet_measure.cpp)
target_link_libraries(bullet_measure PRIVATE tramp_reference tramp_options GTest::gtest GTest::gtest_main)
