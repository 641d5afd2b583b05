# The modal engines' own tests link tramp_modal alone; modal_engine_test.cpp also links the model,
# as the code it must reproduce to round-off (a test may, modal/ may not).
tramp_add_test(modal_unit_tests LABEL unit
  SOURCES step_map_test.cpp net_modes_test.cpp modal_net_test.cpp modal_refusal_test.cpp modal_engine_test.cpp
  LIBS tramp_modal tramp_model)

# modal/ reaches core/ and Eigen, nothing of model/, reference/ or mujoco/ (docs/README.md):
# checked on CMake's graph of a scratch configure of this source tree.
add_test(NAME Modal.LinkGraphReachesOnlyCore
  COMMAND ${PROJECT_SOURCE_DIR}/tests/reports/link_graph_check ${PROJECT_SOURCE_DIR}
    tramp_modal tramp_core tramp_core tramp_options Eigen3::Eigen)
set_tests_properties(Modal.LinkGraphReachesOnlyCore PROPERTIES LABELS unit)
