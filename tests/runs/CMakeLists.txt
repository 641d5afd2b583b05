# runs/: the metrics (batch and streaming), the loop cost, the thread pool, relaxation, run info, the
# model's code paths, the replay's frames.
tramp_add_test(runs_unit_tests LABEL unit
  SOURCES metrics_test.cpp
          engine_factory_test.cpp
          streaming_metrics_test.cpp
          loop_cost_test.cpp
          parallel_test.cpp
          relaxation_test.cpp
          run_info_test.cpp
          model_paths_test.cpp
          replay_frames_test.cpp
          order_of_accuracy_test.cpp
  LIBS tramp_runs tramp_model tramp_exact)
add_test(NAME Runs.OnlyTheFactoryIncludesAnEngine COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/include_graph_check ${PROJECT_SOURCE_DIR})
set_tests_properties(Runs.OnlyTheFactoryIncludesAnEngine PROPERTIES LABELS unit)
