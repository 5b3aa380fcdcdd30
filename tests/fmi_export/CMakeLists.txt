# FMU export (sim_core/fmi_export): the generated modelDescription.xml read back by the importer's own parser and
# checks (sim_core/fmi/src, private to marops_fmi: its folder is added here), the resource file and the state bytes.
marops_add_test(test_fmi_export
  SOURCES model_description_export_test.cpp component_spec_test.cpp state_bytes_test.cpp
  LIBS marops_fmi_export marops_fmi marops_models
  LABELS fmi)
target_include_directories(test_fmi_export PRIVATE ${PROJECT_SOURCE_DIR}/sim_core/fmi/src)

# Export and import back, one type at a time and the whole DP scenario, in process and isolated
# (round_trip_support.hpp): the FMU binary is the module built here, the host executable the one built here (their
# paths given to the tests).
marops_add_test(test_fmi_export_round_trip
  SOURCES fmu_round_trip_test.cpp
  LIBS marops_fmi_export marops_fmi marops_config marops_models
  LABELS fmi)
marops_add_test(test_fmi_export_scenario
  SOURCES fmu_scenario_round_trip_test.cpp
  LIBS marops_fmi_export marops_fmi marops_config marops_models
  LABELS fmi)
foreach(t IN ITEMS test_fmi_export_round_trip test_fmi_export_scenario)
  add_dependencies(${t} marops_fmu marops-fmu-host)
  target_compile_definitions(${t} PRIVATE MAROPS_FMU_MODULE="$<TARGET_FILE:marops_fmu>"
    MAROPS_FMU_HOST_PATH="$<TARGET_FILE:marops-fmu-host>")
endforeach()
# The binary through its C functions (dlopen), as another master calls it.
marops_add_test(test_fmi_export_binary
  SOURCES fmu_binary_test.cpp
  LIBS marops_fmi_export marops_models ${CMAKE_DL_LIBS}
  LABELS fmi)
target_include_directories(test_fmi_export_binary PRIVATE ${PROJECT_SOURCE_DIR}/sim_core/fmi/src)
add_dependencies(test_fmi_export_binary marops_fmu)
target_compile_definitions(test_fmi_export_binary PRIVATE MAROPS_FMU_MODULE="$<TARGET_FILE:marops_fmu>")
# The target gunnerus_fmus's script for gunnerus_dp: every instance exports, and each FMU imports and steps
# (scenario_fmus_test.cmake).
if(TARGET marops)
  add_test(NAME fmi_export.gunnerus_fmus
           COMMAND ${CMAKE_COMMAND} -DMAROPS_BIN=$<TARGET_FILE:marops> -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/gunnerus_fmus
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/scenario_fmus_test.cmake)
  set_tests_properties(fmi_export.gunnerus_fmus PROPERTIES LABELS fmi)
endif()
