add_library(tramp_model
  forces.cpp
  gravity_term.cpp
  link_term.cpp
  contact_term.cpp
  drift_bounds.cpp
  row_sweep.cpp
  integrator.cpp
  symplectic_euler.cpp
  velocity_verlet.cpp
  rk4.cpp
  contact_substep.cpp
  implicit_euler.cpp
  derivative.cpp
  stability.cpp
  model_engine.cpp
)
target_link_libraries(tramp_model PUBLIC tramp_core PRIVATE OpenMP::OpenMP_CXX)
