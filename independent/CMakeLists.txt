# Engine `independent`: the dynamic stage written again from docs/physics.md and docs/metrics.md,
# integrated by Boost.Odeint's error-controlled Dormand–Prince 5(4) with its contact instants
# located, and observed by its own code. It links core/ for the scene description alone and shares
# no code that computes physics or observation (tests/independent proves its links and symbols).
find_package(Boost 1.74 REQUIRED)   # Debian libboost-dev: Odeint is header-only
add_library(tramp_independent
  net_layout.cpp
  derivative.cpp
  measures.cpp
  event_integration.cpp
  observation.cpp
  independent_run.cpp
  static_problems.cpp
  static_relaxation.cpp
  static_run.cpp
  registration.cpp
)
target_link_libraries(tramp_independent PUBLIC tramp_core PRIVATE Boost::headers)
