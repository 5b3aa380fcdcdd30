# The foxglove.websocket.v1 side of `marops serve` against the @foxglove/ws-protocol client (docs/foxglove.md): node's
# test runner, a real server, JSON Schemas checked with ajv; the layout docs/foxglove/marops-layout.json against the
# channels it advertises; the publication rate. run.mjs installs the locked dev dependencies of this folder (npm ci)
# when they are missing.
marops_add_node_test(foxglove_protocol SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/run.mjs LABEL foxglove)
