# Server tests: an in-process server on an ephemeral port with real WebSocket clients. ThreadSanitizer-clean
# (CI: -DMAROPS_TSAN=ON, ctest -L server).
marops_add_test(test_server
  SOURCES server_test.cpp session_test.cpp alarms_test.cpp limits_test.cpp sim_host_test.cpp replay_console_test.cpp http_test.cpp origin_test.cpp
    realtime_test.cpp frame_ring_test.cpp foxglove_test.cpp foxglove_session_test.cpp
  LIBS marops_app
  LABELS server)

# The stepping loop's allocation test replaces the global operator new, so it gets an executable of its own.
marops_add_test(test_server_allocation SOURCES host_allocation_test.cpp LIBS marops_server marops_allocation_counter
  LABELS server)

# The JSON Schemas of docs/protocol/schemas checked against a real session: protocol_transcript records every message
# sent and received, tests/protocol/validate_schemas.py (python3-jsonschema) validates them.
add_executable(protocol_transcript transcript.cpp)
target_link_libraries(protocol_transcript PRIVATE marops_app)
target_compile_definitions(protocol_transcript PRIVATE MAROPS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(marops_tests protocol_transcript)
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME protocol_schemas
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/protocol/validate_schemas.py
            $<TARGET_FILE:protocol_transcript> ${PROJECT_SOURCE_DIR}/docs/protocol/schemas)
  set_tests_properties(protocol_schemas PROPERTIES LABELS "server;protocol" TIMEOUT 180)
endif()
