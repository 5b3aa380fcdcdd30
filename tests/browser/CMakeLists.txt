# Browser tests of the operator panel (web_client/): node's test runner drives Debian's headless chromium through
# playwright-core against a real `marops serve`. run.mjs builds the web client first when web_client/dist is missing
# or stale, and exits 77 (skipped) when /usr/bin/chromium is missing; without node the test is registered as skipped.
if(NOT TARGET marops)
  return()  # MAROPS_BUILD_SERVER=OFF: nothing to test against
endif()
find_program(MAROPS_NODE node)
if(MAROPS_NODE)
  add_test(NAME browser_panel COMMAND ${MAROPS_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/run.mjs
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
else()
  add_test(NAME browser_panel COMMAND sh -c "echo 'SKIP: node not found'; exit 77")
endif()
set_tests_properties(browser_panel PROPERTIES
  ENVIRONMENT "MAROPS_BIN=$<TARGET_FILE:marops>;MAROPS_BROWSER_ARTIFACTS=${CMAKE_CURRENT_BINARY_DIR}/artifacts"
  LABELS browser
  SKIP_RETURN_CODE 77
  TIMEOUT 300
  RUN_SERIAL TRUE)
