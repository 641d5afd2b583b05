# The vocabulary every engine and the suite share: the scene description, the state, the Engine
# interface and the observables every engine is judged by (docs/README.md, dependency graph).
# It depends on nothing of ours, so an engine can link it without linking another engine.
add_library(tramp_core
  scene.cpp
  state.cpp
  observables.cpp
  identifier.cpp
  ball_reach.cpp
)
target_link_libraries(tramp_core PUBLIC tramp_options Eigen3::Eigen)
