add_library(tramp_model
  scene.cpp
  state.cpp
  observables.cpp
  forces.cpp
  gravity_term.cpp
  link_term.cpp
  contact_term.cpp
  integrator.cpp
  symplectic_euler.cpp
  stability.cpp
  model_engine.cpp
  relaxation.cpp
  static_problem.cpp
  equilibrium.cpp
)
target_link_libraries(tramp_model PUBLIC tramp_options Eigen3::Eigen)
