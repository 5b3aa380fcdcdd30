marops_add_test(test_crane
  SOURCES crane_kinematics_test.cpp crane_test.cpp compensation_test.cpp crane_scenario_test.cpp coupled_test.cpp
          crane_geometry_test.cpp crane_motion_test.cpp
  LIBS marops_models marops_config nlohmann_json::nlohmann_json
  LABELS crane)
# Counts the global operator new, so in an executable of its own.
marops_add_test(test_crane_allocation SOURCES crane_allocation_test.cpp LIBS marops_models marops_allocation_counter LABELS crane)
