# Running cases (docs/cli.md `tramp run`): the engine factory (the one library that knows every
# engine), the runner and its stages, relaxation, static problems, the streaming metrics, ball.csv,
# VTK frames, the output budget, run info.
add_library(tramp_runs
  engine_factory.cpp
  metrics.cpp
  relaxation.cpp
  relaxation_ladder.cpp
  memory_estimate.cpp
  time_estimate.cpp
  static_problem.cpp
  loop_cost.cpp
  ball_csv.cpp
  replay_frames.cpp
  output_budget.cpp
  vtk_frames.cpp
  parallel.cpp
  runner.cpp
  run_info.cpp
  machine_info.cpp
  model_paths.cpp
  order_of_accuracy.cpp
)
# The engines are PRIVATE: only engine_factory.cpp includes their registrations, and every other
# folder sees them through it (tests/runs/include_graph_check).
target_link_libraries(tramp_runs PUBLIC tramp_tables tramp_core tramp_options Threads::Threads
  PRIVATE tramp_model tramp_exact tramp_modal)
target_compile_definitions(tramp_runs PRIVATE TRAMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# `tramp --version` names the project version; only run_info.cpp needs it.
set_source_files_properties(run_info.cpp PROPERTIES COMPILE_DEFINITIONS TRAMP_VERSION="${PROJECT_VERSION}")
if(TRAMP_WITH_BULLET)
  target_link_libraries(tramp_runs PRIVATE tramp_reference)
  target_compile_definitions(tramp_runs PRIVATE TRAMP_WITH_BULLET)
endif()
if(TRAMP_WITH_MUJOCO)
  target_link_libraries(tramp_runs PRIVATE tramp_mujoco)
  target_compile_definitions(tramp_runs PRIVATE TRAMP_WITH_MUJOCO)
endif()
