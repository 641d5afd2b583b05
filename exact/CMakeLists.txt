# Engine `exact`: static equilibria solved directly (Newton with Eigen). It depends only on core/,
# never on the model it judges.
add_library(tramp_exact
  equilibrium.cpp
  registration.cpp
)
target_link_libraries(tramp_exact PUBLIC tramp_core)
