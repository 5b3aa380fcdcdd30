# The config layer (sim_core/config): the JSON reader, scenario loading, extends, parameter sets, value overrides and
# the scenario sections (operator inputs, environment, alarms) and the scene hull.
marops_add_test(test_config
  SOURCES json_reader_test.cpp scenario_test.cpp scenario_sections_test.cpp scene_test.cpp
  LIBS marops_config marops_models
  LABELS config)

# SSP 1.0 import and export (ssp_writer_test: a scenario written and read back): the system structures of
# data/ssp, an .ssp zipped here with libzip, and a Reference FMU from
# ../shared/fmus (MAROPS_SHARED_DIR; the test skips, saying so, when it is absent).
set(MAROPS_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "Folder of the third-party test files (fmus/)")
find_package(libzip REQUIRED)
marops_add_test(test_ssp
  SOURCES ssp_test.cpp ssp_writer_test.cpp
  LIBS marops_config marops_models libzip::zip
  LABELS config)
target_compile_definitions(test_ssp PRIVATE MAROPS_FMU_DIR="${MAROPS_SHARED_DIR}/fmus")
