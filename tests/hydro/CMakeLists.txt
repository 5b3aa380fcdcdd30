if(TARGET marops_models_hydro)
  marops_add_test(test_hydro
    SOURCES special_functions_test.cpp section_bem_test.cpp multipole_test.cpp strip_theory_test.cpp
            forward_speed_test.cpp
            hull_database_test.cpp roll_damping_test.cpp
    LIBS marops_models_hydro LABELS hydro)
endif()
