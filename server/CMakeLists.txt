# The `marops` executable: the CLI (run, inspect: server/src/cli_*.cpp) and the server, console and replay commands
# (registered through add_server_commands in server/src/server_commands.hpp).
# All .cpp files in server/src/ except main.cpp form marops_app, so tests can link the same code.
file(GLOB marops_app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(REMOVE_ITEM marops_app_sources ${CMAKE_CURRENT_SOURCE_DIR}/src/main.cpp)
add_library(marops_app STATIC ${marops_app_sources})
target_include_directories(marops_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(marops_app PUBLIC marops_models CLI11::CLI11 Boost::headers websocketpp::websocketpp Threads::Threads)
if(TARGET marops_protocol)
  target_link_libraries(marops_app PUBLIC marops_protocol)
endif()
target_compile_definitions(marops_app PUBLIC MAROPS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(marops src/main.cpp)
target_link_libraries(marops PRIVATE marops_app)
