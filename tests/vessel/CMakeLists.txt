marops_add_test(test_vessel SOURCES vessel_statics_test.cpp vessel_dynamics_test.cpp vessel_waves_test.cpp
  force_rao_test.cpp vessel_setup_test.cpp vessel_allocation_test.cpp LIBS marops_models LABELS vessel)
