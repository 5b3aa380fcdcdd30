# Exports the FMU of every instance of a scenario (cmake -P; the target gunnerus_fmus runs it, server/CMakeLists.txt):
#   cmake -DMAROPS_BIN=build/server/marops -DSCENARIO=scenarios/gunnerus_dp.json -DOUT_DIR=build/fmus/gunnerus_dp
#         -P server/fmus/export_scenario_fmus.cmake
# The instances are read from the scenario when this runs (`marops inspect SCENARIO --json`); each becomes
# OUT_DIR/NAME.fmu by `marops export-fmu --scenario SCENARIO --instance NAME --out OUT_DIR/NAME.fmu` (docs/fmi.md,
# "Exporting"). An .fmu in OUT_DIR that names no instance (one renamed or removed since) is deleted. Fails on the
# first instance that does not export, with marops's message.
cmake_minimum_required(VERSION 3.25)
foreach(var IN ITEMS MAROPS_BIN SCENARIO OUT_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "export_scenario_fmus.cmake needs -D${var}=...")
  endif()
endforeach()

execute_process(COMMAND ${MAROPS_BIN} inspect ${SCENARIO} --json
                OUTPUT_VARIABLE description ERROR_VARIABLE error RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "marops inspect ${SCENARIO} failed (${status}): ${error}")
endif()
string(JSON count LENGTH "${description}" instances)
if(count EQUAL 0)
  message(FATAL_ERROR "${SCENARIO} has no instances")
endif()

file(MAKE_DIRECTORY ${OUT_DIR})
set(wanted)
math(EXPR last "${count} - 1")
foreach(i RANGE ${last})
  string(JSON name GET "${description}" instances ${i} name)
  list(APPEND wanted ${OUT_DIR}/${name}.fmu)
  execute_process(COMMAND ${MAROPS_BIN} export-fmu --scenario ${SCENARIO} --instance ${name}
                          --out ${OUT_DIR}/${name}.fmu
                  OUTPUT_VARIABLE output ERROR_VARIABLE error RESULT_VARIABLE status)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "instance ${name} of ${SCENARIO} did not export (${status}): ${error}")
  endif()
  string(STRIP "${output}" output)
  message(STATUS "${output}")
endforeach()

file(GLOB present ${OUT_DIR}/*.fmu)
foreach(f IN LISTS present)
  if(NOT f IN_LIST wanted)
    file(REMOVE ${f})
    message(STATUS "removed ${f}: no instance of ${SCENARIO} has that name")
  endif()
endforeach()
