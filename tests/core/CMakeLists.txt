marops_add_test(test_core
  SOURCES
    time_test.cpp
    native_component_test.cpp
    cvode_integrator_test.cpp
    system_test.cpp
    execution_test.cpp
    observer_test.cpp
    pacer_test.cpp
    scenario_test.cpp
    allocation_test.cpp
  LIBS marops_models
  LABELS core)
