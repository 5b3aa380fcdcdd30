# End-to-end tests of the `marops` command line (runs the real binary).
if(TARGET marops)
  marops_add_test(test_cli SOURCES cli_test.cpp cli_errors_test.cpp cli_plot_test.cpp cli_first_use_test.cpp
                 cli_ssp_test.cpp
                 cli_export_fmu_test.cpp cli_export_ssp_test.cpp
                 LIBS marops_core nlohmann_json::nlohmann_json LABELS cli)
  target_compile_definitions(test_cli PRIVATE MAROPS_BIN="$<TARGET_FILE:marops>")
  add_dependencies(test_cli marops)
endif()

# Simulation results pinned by hash (tests/cli/pinned_results.cmake says which and why).
if(TARGET marops)
  add_test(NAME cli.pinned_results
           COMMAND ${CMAKE_COMMAND} -DMAROPS_BIN=$<TARGET_FILE:marops> -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/pinned_results.cmake)
  set_tests_properties(cli.pinned_results PROPERTIES LABELS cli)
  add_dependencies(marops_tests marops)
endif()

# The SVG plot module of the applications (server/apps/plot), on its own; its output is parsed with pugixml.
find_package(pugixml REQUIRED)
marops_add_test(test_plot SOURCES plot_svg_test.cpp LIBS marops_app pugixml::pugixml LABELS cli)

# The committed Gunnerus hydrodynamic database against a recomputation (server/apps/cli_hydro: the same settings).
marops_add_test(test_hydro_cli SOURCES hydro_database_test.cpp LIBS marops_app LABELS cli)

# The keyboard console's status line (server/apps/console.cpp), a pure function.
marops_add_test(test_console_status SOURCES console_status_test.cpp LIBS marops_app LABELS cli)

# The sweep file reader (server/apps/sweep_file.cpp), on the config layer alone.
marops_add_test(test_sweep_file SOURCES sweep_file_test.cpp LIBS marops_campaign_files LABELS cli)
