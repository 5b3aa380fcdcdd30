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
