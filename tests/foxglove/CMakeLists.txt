# The foxglove.websocket.v1 side of `marops serve` against the @foxglove/ws-protocol client (docs/foxglove.md): node's
# test runner, a real server, JSON Schemas checked with ajv. run.mjs installs the locked dev dependencies of this
# folder (npm ci) when they are missing; without node the test is registered as skipped.
if(NOT TARGET marops)
  return()
endif()
find_program(MAROPS_NODE node)
if(MAROPS_NODE)
  add_test(NAME foxglove_protocol COMMAND ${MAROPS_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/run.mjs
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
else()
  add_test(NAME foxglove_protocol COMMAND sh -c "echo 'SKIP: node not found'; exit 77")
endif()
set_tests_properties(foxglove_protocol PROPERTIES
  ENVIRONMENT "MAROPS_BIN=$<TARGET_FILE:marops>"
  LABELS foxglove
  SKIP_RETURN_CODE 77
  TIMEOUT 300
  RUN_SERIAL TRUE)
