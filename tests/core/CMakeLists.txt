marops_add_test(test_core
  SOURCES
    time_test.cpp
    native_component_test.cpp
    cvode_integrator_test.cpp
    system_test.cpp
    execution_test.cpp
    observer_test.cpp
    pacer_test.cpp
  LIBS marops_models
  LABELS core)

# The allocation test replaces the global operator new, so it gets an executable of its own.
marops_add_test(test_core_allocation SOURCES allocation_test.cpp LIBS marops_models marops_config marops_allocation_counter LABELS core)
