# marops_config: the config layer above the stepping core. The one JSON reader with path-named errors, scenario
# loading, "extends", parameter sets and value overrides, and the scenario sections that name variables (operator
# inputs, environment map, alarms) and the scene (the hull to draw). The core below it knows nothing of JSON files.
add_library(marops_config
  src/json_reader.cpp
  src/values.cpp
  src/extends.cpp
  src/sections.cpp
  src/scene.cpp
  src/scenario.cpp
  src/paths.cpp
  src/column_infos.cpp
)
target_include_directories(marops_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# The scene's hull is read, scaled and meshed with the seakeeping library (always built: see models/CMakeLists.txt).
target_link_libraries(marops_config PUBLIC marops_core marops_models_seakeeping nlohmann_json::nlohmann_json
  PRIVATE marops_fmi)
# A component of type "fmu" is imported by marops_fmi (sim_core/fmi).
