marops_add_test(test_core
  SOURCES
    time_test.cpp
    native_component_test.cpp
    enum_names_test.cpp
    declared_state_test.cpp
    cvode_integrator_test.cpp
    serial_vector_ops_test.cpp
    system_test.cpp
    execution_test.cpp
    observer_test.cpp
    pacer_test.cpp
    math_constants_test.cpp
    math_dft_test.cpp
    math_angles_test.cpp
    math_frames_test.cpp
    math_percentile_test.cpp
    numeric_table_test.cpp
    number_text_test.cpp
    suggest_test.cpp
  LIBS marops_models
  LABELS core)

# The allocation test replaces the global operator new, so it gets an executable of its own.
marops_add_test(test_core_allocation SOURCES allocation_test.cpp LIBS marops_models marops_config marops_allocation_counter LABELS core)
