# Campaigns (docs/campaigns.md): the sweep's sampling, statistics over a window and over seeds (unit tests), and the
# sweep's modes end to end (seeds, shards and merge, MPI), running the real binary; the operability search (unit tests
# on synthetic criteria), its file reader, and `marops operability` end to end.
marops_add_test(test_campaign SOURCES distributions_test.cpp sampling_test.cpp statistics_test.cpp sweep_fields_test.cpp
                operability_search_test.cpp operability_file_test.cpp
                LIBS marops_app LABELS campaign)

if(TARGET marops)
  marops_add_test(test_campaign_cli SOURCES sweep_modes_test.cpp LIBS marops_core LABELS campaign)
  target_compile_definitions(test_campaign_cli PRIVATE MAROPS_BIN="$<TARGET_FILE:marops>"
                             MAROPS_MPIEXEC="${MPIEXEC_EXECUTABLE}" MAROPS_HAVE_MPI=$<BOOL:${MAROPS_HAVE_MPI}>)
  target_include_directories(test_campaign_cli PRIVATE ${PROJECT_SOURCE_DIR}/tests/cli)
  add_dependencies(test_campaign_cli marops)
  # `marops operability` on the example study (about 10 s of CPU per run, two runs), its polar plot parsed by pugixml.
  find_package(pugixml REQUIRED)
  marops_add_test(test_operability_cli SOURCES operability_cli_test.cpp LIBS marops_core pugixml::pugixml LABELS campaign)
  target_compile_definitions(test_operability_cli PRIVATE MAROPS_BIN="$<TARGET_FILE:marops>")
  target_include_directories(test_operability_cli PRIVATE ${PROJECT_SOURCE_DIR}/tests/cli)
  add_dependencies(test_operability_cli marops)
endif()
