marops_add_test(test_ocean SOURCES spectrum_test.cpp torsethaugen_test.cpp measured_waves_test.cpp environment_test.cpp wave_phasors_test.cpp wave_systems_test.cpp LIBS marops_models LABELS ocean)
