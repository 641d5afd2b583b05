tramp_add_test(mujoco_tests LABEL unit
  SOURCES mujoco_engine_test.cpp
  LIBS tramp_mujoco tramp_validation tramp_studies tramp_exact)

# The measurements behind mujoco/README.md. They print tables and assert nothing about speed, so
# they are a tool, not tests: `./build/release/tests/mujoco/mujoco_measure`.
add_executable(mujoco_measure mujoco_measure.cpp)
target_link_libraries(mujoco_measure PRIVATE tramp_mujoco tramp_validation tramp_studies tramp_exact tramp_options)
