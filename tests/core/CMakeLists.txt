tramp_add_test(core_unit_tests LABEL unit
  SOURCES state_test.cpp
          contact_phases_test.cpp
          identifier_test.cpp
          scene_test.cpp
          footprint_test.cpp
          engine_names_test.cpp
          metric_families_test.cpp
          ball_reach_test.cpp
          observables_test.cpp
  LIBS tramp_core)
