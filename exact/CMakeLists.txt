# Engine `exact`: static equilibria solved directly (an energy minimum found by Newton's method
# with a Levenberg–Marquardt shift, on Eigen). It depends only on core/, never on the model it
# judges.
add_library(tramp_exact
  equilibrium.cpp
  minimiser.cpp
  potential.cpp
  registration.cpp
)
target_link_libraries(tramp_exact PUBLIC tramp_core)
