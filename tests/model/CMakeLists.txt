tramp_add_test(model_unit_tests LABEL unit
  SOURCES geometry_test.cpp forces_test.cpp dynamics_test.cpp energy_test.cpp stability_test.cpp
    integrator_order_test.cpp row_sweep_test.cpp force_terms_test.cpp integrator_branches_test.cpp
    integrator_stability_test.cpp contact_events_test.cpp dormand_prince5_test.cpp thread_team_test.cpp
  LIBS tramp_model tramp_exact tramp_validation)
