tramp_add_test(stability_tests LABEL stability
  SOURCES hard_cases_test.cpp stability_map_test.cpp estimate_safety_test.cpp
  LIBS tramp_validation tramp_studies tramp_model)
