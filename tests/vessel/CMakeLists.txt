marops_add_test(test_vessel SOURCES vessel_statics_test.cpp vessel_dynamics_test.cpp vessel_waves_test.cpp
  force_rao_test.cpp vessel_setup_test.cpp vessel_cummins_test.cpp vessel_drift_test.cpp LIBS marops_models
  marops_models_hydro marops_config LABELS vessel)

# The allocation test counts every operator new, so it gets an executable of its own.
marops_add_test(test_vessel_allocation SOURCES vessel_allocation_test.cpp LIBS marops_models marops_allocation_counter
  LABELS vessel)
