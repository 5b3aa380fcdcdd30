# Browser tests of the operator panel (web_client/): node's test runner drives Debian's headless chromium through
# playwright-core against a real `marops serve`. run.mjs builds the web client first when web_client/dist is missing
# or stale, and exits 77 (skipped) when /usr/bin/chromium is missing.
marops_add_node_test(browser_panel SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/run.mjs LABEL browser
  ENVIRONMENT "MAROPS_BROWSER_ARTIFACTS=${CMAKE_CURRENT_BINARY_DIR}/artifacts")
