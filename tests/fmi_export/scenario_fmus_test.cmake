# The FMUs of every Gunnerus DP instance, as the target gunnerus_fmus builds them (cmake -P; CTest runs it):
#   cmake -DMAROPS_BIN=... -DSOURCE_DIR=... -DWORK_DIR=... -P tests/fmi_export/scenario_fmus_test.cmake
# runs the target's own script (server/fmus/export_scenario_fmus.cmake) for scenarios/gunnerus_dp.json into
# WORK_DIR/fmus, then checks that every instance `marops inspect` lists has its FMU, that a scenario of those FMUs
# alone imports them (the importer's checks of modelDescription.xml and the binary) and lists each instance with its
# type and as many variables as the native instance, and that it runs 0.1 s (setup, initialize, steps).
cmake_minimum_required(VERSION 3.25)
foreach(var IN ITEMS MAROPS_BIN SOURCE_DIR WORK_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "scenario_fmus_test.cmake needs -D${var}=...")
  endif()
endforeach()
set(scenario ${SOURCE_DIR}/scenarios/gunnerus_dp.json)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
set(ENV{XDG_CACHE_HOME} ${WORK_DIR}/cache)  # the FMUs are unpacked there, not into the user's cache

function(run_or_fail what)
  execute_process(COMMAND ${ARGN} OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE status)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${what} failed (${status}):\n${out}${err}")
  endif()
  set(output "${out}" PARENT_SCOPE)
endfunction()

run_or_fail("the export" ${CMAKE_COMMAND} -DMAROPS_BIN=${MAROPS_BIN} -DSCENARIO=${scenario}
            -DOUT_DIR=${WORK_DIR}/fmus -P ${SOURCE_DIR}/server/fmus/export_scenario_fmus.cmake)
run_or_fail("marops inspect ${scenario}" ${MAROPS_BIN} inspect ${scenario} --json)
set(native "${output}")
string(JSON count LENGTH "${native}" instances)
math(EXPR last "${count} - 1")

# A scenario of the FMUs alone (no connections, no scene):
# {"name", "base_step_s", "duration_s", "components": [{"name", "type": "fmu", "fmu"}...]}.
string(JSON base_step GET "${native}" base_step_s)
set(fmus "{\"name\": \"gunnerus_dp_fmus\", \"base_step_s\": ${base_step}, \"duration_s\": 0.1, \"components\": []}")
foreach(i RANGE ${last})
  string(JSON name GET "${native}" instances ${i} name)
  if(NOT EXISTS ${WORK_DIR}/fmus/${name}.fmu)
    message(FATAL_ERROR "instance ${name} has no FMU: ${WORK_DIR}/fmus/${name}.fmu")
  endif()
  string(JSON fmus SET "${fmus}" components ${i}
         "{\"name\": \"${name}\", \"type\": \"fmu\", \"fmu\": \"fmus/${name}.fmu\"}")
endforeach()
file(GLOB written ${WORK_DIR}/fmus/*.fmu)
list(LENGTH written written_count)
if(NOT written_count EQUAL count)
  message(FATAL_ERROR "${count} instances, but ${written_count} FMUs: ${written}")
endif()
file(WRITE ${WORK_DIR}/fmus.json "${fmus}")

run_or_fail("marops inspect of the FMUs" ${MAROPS_BIN} inspect ${WORK_DIR}/fmus.json --json)
set(imported "${output}")
foreach(i RANGE ${last})
  foreach(key IN ITEMS name type)
    string(JSON a GET "${native}" instances ${i} ${key})
    string(JSON b GET "${imported}" instances ${i} ${key})
    if(NOT a STREQUAL b)
      message(FATAL_ERROR "instance ${i}: ${key} ${a} natively, ${b} as an FMU")
    endif()
  endforeach()
  string(JSON a LENGTH "${native}" instances ${i} variables)
  string(JSON b LENGTH "${imported}" instances ${i} variables)
  if(NOT a EQUAL b)
    string(JSON name GET "${native}" instances ${i} name)
    message(FATAL_ERROR "instance ${name}: ${a} variables natively, ${b} as an FMU")
  endif()
endforeach()
run_or_fail("marops run of the FMUs" ${MAROPS_BIN} run ${WORK_DIR}/fmus.json --quiet --out ${WORK_DIR}/run)
message(STATUS "${count} instances of gunnerus_dp.json exported, imported and stepped as FMUs")
