tramp_add_test(model_unit_tests LABEL unit
  SOURCES geometry_test.cpp forces_test.cpp dynamics_test.cpp energy_test.cpp row_sweep_test.cpp force_terms_test.cpp
    thread_team_test.cpp
    integrators/stability_test.cpp integrators/integrator_order_test.cpp integrators/integrator_branches_test.cpp
    integrators/integrator_stability_test.cpp integrators/contact_events_test.cpp integrators/dormand_prince5_test.cpp
    integrators/adaptive_test.cpp integrators/shape_stable_dt_test.cpp
  LIBS tramp_model tramp_exact tramp_validation)
