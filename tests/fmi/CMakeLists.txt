# FMU import (sim_core/fmi). The Modelica Association's Reference FMUs are read from ../shared/fmus next to the
# source tree (MAROPS_SHARED_DIR overrides the folder); tests that need them skip, saying so, when it is absent.
# Malformed FMUs are written by the tests with libzip.
set(MAROPS_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "Folder of the third-party test files (fmus/)")
find_package(libzip REQUIRED)
marops_add_test(test_fmi
  SOURCES fmu_reference_test.cpp fmu_types_test.cpp fmu_scenario_test.cpp fmu_validation_test.cpp fmu_cache_test.cpp
  LIBS marops_fmi marops_config marops_models libzip::zip
  LABELS fmi)
target_compile_definitions(test_fmi PRIVATE MAROPS_FMU_DIR="${MAROPS_SHARED_DIR}/fmus")
# The allocation count replaces the global operator new: an executable of its own.
marops_add_test(test_fmi_allocation
  SOURCES fmu_allocation_test.cpp
  LIBS marops_fmi marops_allocation_counter
  LABELS fmi)
target_compile_definitions(test_fmi_allocation PRIVATE MAROPS_FMU_DIR="${MAROPS_SHARED_DIR}/fmus")

# FMUs built here from the project's own FMI declarations. FMI 2.0 (test_fmus/test_fmu.cpp), one per behaviour of
# doStep: Counter behaves; Segfault, Abort, Hang and Exit (exit code 3) misbehave from fail_at_s on. FMI 1.0
# (test_fmus/fmi1_test_fmu.cpp): Dahlquist1, and Incomplete1 that lacks two of the standard's functions. Each is a
# shared library staged with its modelDescription.xml and zipped into <id>.fmu (cmake -E tar --format=zip) at build
# time. They are built without the sanitizers, like a third party's binary: an intentional crash must reach the
# kernel as the signal it is.
set(test_fmu_stage ${CMAKE_CURRENT_BINARY_DIR}/test_fmus)
set(test_fmu_files)
# marops_test_fmu(ID SOURCE MODEL_DESCRIPTION [DEFINITION...]): <ID>.fmu from SOURCE compiled with MAROPS_TEST_FMU_ID=ID
# and the definitions, and MODEL_DESCRIPTION configured with MAROPS_TEST_FMU_ID.
function(marops_test_fmu id source description)
  set(MAROPS_TEST_FMU_ID ${id})
  configure_file(${description} ${test_fmu_stage}/${id}/modelDescription.xml @ONLY)
  add_library(marops_test_fmu_${id} MODULE ${source})
  target_compile_definitions(marops_test_fmu_${id} PRIVATE MAROPS_TEST_FMU_ID=${id} ${ARGN})
  target_compile_options(marops_test_fmu_${id} PRIVATE -fno-sanitize=all -fvisibility=hidden)
  target_link_options(marops_test_fmu_${id} PRIVATE -fno-sanitize=all)
  set_target_properties(marops_test_fmu_${id} PROPERTIES PREFIX "" OUTPUT_NAME ${id}
    LIBRARY_OUTPUT_DIRECTORY ${test_fmu_stage}/${id}/binaries/linux64)
  add_custom_command(OUTPUT ${test_fmu_stage}/${id}.fmu
    COMMAND ${CMAKE_COMMAND} -E rm -f ${test_fmu_stage}/${id}.fmu
    COMMAND ${CMAKE_COMMAND} -E tar cf ${test_fmu_stage}/${id}.fmu --format=zip modelDescription.xml binaries
    WORKING_DIRECTORY ${test_fmu_stage}/${id}
    DEPENDS marops_test_fmu_${id} ${test_fmu_stage}/${id}/modelDescription.xml
    COMMENT "Zipping the test FMU ${id}.fmu")
  set(test_fmu_files ${test_fmu_files} ${test_fmu_stage}/${id}.fmu PARENT_SCOPE)
endfunction()
foreach(pair IN ITEMS "Counter;0" "Segfault;1" "Abort;2" "Hang;3" "Exit;4")
  list(GET pair 0 id)
  list(GET pair 1 behaviour)
  marops_test_fmu(${id} test_fmus/test_fmu.cpp test_fmus/modelDescription.xml.in MAROPS_TEST_FMU_BEHAVIOUR=${behaviour})
endforeach()
marops_test_fmu(Dahlquist1 test_fmus/fmi1_test_fmu.cpp test_fmus/modelDescription1.xml.in)
marops_test_fmu(Incomplete1 test_fmus/fmi1_test_fmu.cpp test_fmus/modelDescription1.xml.in MAROPS_TEST_FMU1_INCOMPLETE)
add_custom_target(marops_test_fmus DEPENDS ${test_fmu_files})

# Process isolation: the test FMUs and the Reference FMUs in the host process, and in scenarios; then a served run (an in-process server, as tests/server) whose FMU crashes. The host executable is named
# by MAROPS_FMU_HOST (the tests set it: the test binaries are not next to it).
marops_add_test(test_fmi_isolation
  SOURCES fmu_isolation_test.cpp fmu_isolation_reference_test.cpp fmu_isolation_scenario_test.cpp
  LIBS marops_fmi marops_config marops_models
  LABELS fmi)
marops_add_test(test_fmi_isolation_served
  SOURCES fmu_isolation_served_test.cpp
  LIBS marops_fmi marops_server marops_client
  LABELS fmi)
# FMI 1.0 Co-Simulation: the FMUs built above, in process, isolated and in scenarios; the validation of FMI 1.0
# descriptions (with FMUs the tests write).
marops_add_test(test_fmi1
  SOURCES fmu1_test.cpp fmu1_scenario_test.cpp fmu1_validation_test.cpp
  LIBS marops_fmi marops_config marops_models libzip::zip
  LABELS fmi)
foreach(t IN ITEMS test_fmi_isolation test_fmi_isolation_served test_fmi1)
  add_dependencies(${t} marops_test_fmus marops-fmu-host)
  target_compile_definitions(${t} PRIVATE MAROPS_FMU_DIR="${MAROPS_SHARED_DIR}/fmus"
    MAROPS_TEST_FMUS="${test_fmu_stage}" MAROPS_FMU_HOST_PATH="$<TARGET_FILE:marops-fmu-host>")
endforeach()
