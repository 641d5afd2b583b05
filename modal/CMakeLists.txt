# Engines `modal` and `modal_exact`: a linear net predicted mode by mode (docs/engines.md). They
# depend only on core/ (and Eigen), never on the model they judge: their step maps are derived
# here from docs/integrators.md (tests/modal/link_graph proves the graph).
add_library(tramp_modal
  step_map.cpp
  net_modes.cpp
  modal_net.cpp
  modal_refusal.cpp
  modal_engine.cpp
  registration.cpp
)
target_link_libraries(tramp_modal PUBLIC tramp_core)
