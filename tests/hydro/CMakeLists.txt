if(TARGET marops_models_hydro)
  marops_add_test(test_hydro
    SOURCES special_functions_test.cpp section_bem_test.cpp multipole_test.cpp strip_theory_test.cpp
            forward_speed_test.cpp
            hull_database_test.cpp roll_damping_test.cpp
    LIBS marops_models_hydro LABELS hydro)
  # These three index the six rigid-body modes (kSurge..kYaw) where the section tests index the section's three
  # (hydro_test_common.hpp): compiled on their own, not in the unity batch (tests/CMakeLists.txt).
  set_source_files_properties(strip_theory_test.cpp forward_speed_test.cpp hull_database_test.cpp
    PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
endif()
