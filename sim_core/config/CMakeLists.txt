# marops_config: the config layer above the stepping core. The one JSON reader with path-named errors, scenario
# loading, "extends", parameter sets and value overrides, and the scenario sections that name variables (operator
# inputs, environment map, alarms). The core below it knows nothing of JSON files.
add_library(marops_config
  src/json_reader.cpp
  src/values.cpp
  src/extends.cpp
  src/sections.cpp
  src/scenario.cpp
  src/paths.cpp
)
target_include_directories(marops_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(marops_config PUBLIC marops_core nlohmann_json::nlohmann_json)
