# server/ holds three layers, each pointing down only:
#   src/     marops_server  the real-time server library: simulation host, session rules, transport, HTTP, telemetry,
#                           alarms (no CLI, no model by name)
#   client/  marops_client  the C++ WebSocket client library for marops.v1 (scripts, the console, tests)
#   apps/    marops         the command-line applications (run, inspect, sweep, plot, hydro, replay, console, serve);
#                           marops_app is every application but main.cpp (the sweep and operation file readers and
#                           cli_common are marops_campaign_files, below), so tests link the same code; apps/plot/
#                           is the one SVG writer and the figures (time plots, box plots, line plots)
file(GLOB marops_server_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(marops_server STATIC ${marops_server_sources})
target_include_directories(marops_server PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(marops_server PUBLIC marops_protocol marops_config marops_models Boost::headers websocketpp::websocketpp
  Threads::Threads)

file(GLOB marops_client_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/client/*.cpp)
add_library(marops_client STATIC ${marops_client_sources})
target_include_directories(marops_client PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/client)
target_link_libraries(marops_client PUBLIC marops_protocol Boost::headers websocketpp::websocketpp Threads::Threads)

file(GLOB marops_app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/apps/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/apps/plot/*.cpp)
# marops_campaign_files: the readers of the campaign files (sweep and operation files) and the CLI helpers they use,
# on the config layer alone (no server, no sockets), so that their fuzz harnesses (tests/fuzz) link them without the
# rest of the applications.
set(marops_campaign_files_sources ${CMAKE_CURRENT_SOURCE_DIR}/apps/sweep_file.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/apps/operability_file.cpp ${CMAKE_CURRENT_SOURCE_DIR}/apps/cli_common.cpp)
add_library(marops_campaign_files STATIC ${marops_campaign_files_sources})
target_include_directories(marops_campaign_files PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/apps)
target_link_libraries(marops_campaign_files PUBLIC marops_config)
list(REMOVE_ITEM marops_app_sources ${CMAKE_CURRENT_SOURCE_DIR}/apps/main.cpp ${marops_campaign_files_sources})
add_library(marops_app STATIC ${marops_app_sources})
target_include_directories(marops_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/apps)
target_link_libraries(marops_app PUBLIC marops_campaign_files marops_server marops_client marops_models marops_fmi_export
  CLI11::CLI11)
target_compile_definitions(marops_app PUBLIC MAROPS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# MPI is optional: apps/sweep_mpi.cpp, the one file that calls it, refuses --mpi when it is absent.
if(MAROPS_WITH_MPI)
  set(MPI_CXX_SKIP_MPICXX ON)  # the C API only (the C++ bindings are deprecated)
  find_package(MPI COMPONENTS CXX)
endif()
if(MPI_CXX_FOUND)
  target_link_libraries(marops_app PUBLIC MPI::MPI_CXX)
  target_compile_definitions(marops_app PRIVATE MAROPS_HAVE_MPI)
  message(STATUS "marops sweep --mpi: with MPI ${MPI_CXX_VERSION}")
else()
  message(STATUS "marops sweep --mpi: without MPI (none found, or MAROPS_WITH_MPI=OFF)")
endif()
set(MAROPS_HAVE_MPI ${MPI_CXX_FOUND} CACHE INTERNAL "marops was built with MPI")

# HDF5 is optional too: apps/hdf5/ (the only files that include it) writes `--format hdf5`; without it
# apps/result_format.cpp refuses that format.
if(MAROPS_WITH_HDF5)
  find_package(HDF5 COMPONENTS C)
endif()
if(HDF5_FOUND)
  file(GLOB marops_hdf5_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/apps/hdf5/*.cpp)
  # marops_hdf5: HDF5's C API as one target (the tests of tests/results read the files with it too).
  add_library(marops_hdf5 INTERFACE)
  target_include_directories(marops_hdf5 SYSTEM INTERFACE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
  target_link_libraries(marops_hdf5 INTERFACE ${HDF5_C_LIBRARIES})
  target_compile_definitions(marops_hdf5 INTERFACE MAROPS_HAVE_HDF5 ${HDF5_C_DEFINITIONS})
  target_sources(marops_app PRIVATE ${marops_hdf5_sources})
  target_link_libraries(marops_app PRIVATE marops_hdf5)
  message(STATUS "marops --format hdf5: with HDF5 ${HDF5_VERSION}")
else()
  message(STATUS "marops --format hdf5: without HDF5 (none found, or MAROPS_WITH_HDF5=OFF)")
endif()

add_executable(marops apps/main.cpp)
target_link_libraries(marops PRIVATE marops_app)
# export-fmu packages the FMU binary built next to the program (sim_core/fmi_export).
add_dependencies(marops marops_fmu)

# gunnerus_fmus (not built by default): the FMU of every instance of the Gunnerus scenarios, in
# <build>/fmus/<scenario>/<instance>.fmu, the instances read from each scenario when it runs
# (fmus/export_scenario_fmus.cmake, docs/fmi.md "Exporting"). It exports them all every time it is built.
set(marops_fmu_scenarios gunnerus_dp gunnerus_crane)
set(marops_fmu_commands)
foreach(scenario IN LISTS marops_fmu_scenarios)
  list(APPEND marops_fmu_commands
    COMMAND ${CMAKE_COMMAND} -DMAROPS_BIN=$<TARGET_FILE:marops>
            -DSCENARIO=${PROJECT_SOURCE_DIR}/scenarios/${scenario}.json -DOUT_DIR=${PROJECT_BINARY_DIR}/fmus/${scenario}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/fmus/export_scenario_fmus.cmake)
endforeach()
add_custom_target(gunnerus_fmus ${marops_fmu_commands}
  COMMENT "Exporting every instance of ${marops_fmu_scenarios} as an FMU into ${PROJECT_BINARY_DIR}/fmus/"
  VERBATIM)
add_dependencies(gunnerus_fmus marops)
