# marops_protocol: the marops.v1 messages (docs/protocol.md), JSON encode/decode and validation, error codes.
# No socket code: the server and the C++ client link it; tests/protocol tests it alone.
add_library(marops_protocol STATIC
  src/protocol.cpp
  src/client_messages.cpp
  src/server_messages.cpp
  src/catalogue.cpp)
target_include_directories(marops_protocol PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(marops_protocol PUBLIC marops_core marops_config nlohmann_json::nlohmann_json)
