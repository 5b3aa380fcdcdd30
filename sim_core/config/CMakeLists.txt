# marops_config: the config layer above the stepping core. The one JSON reader with path-named errors, scenario
# loading, "extends", parameter sets and value overrides, and the scenario sections that name variables (operator
# inputs, environment map, alarms) and the scene (the hull to draw). The core below it knows nothing of JSON files.
find_package(pugixml REQUIRED)
add_library(marops_config
  src/json_reader.cpp
  src/values.cpp
  src/extends.cpp
  src/sections.cpp
  src/scene.cpp
  src/scenario.cpp
  src/paths.cpp
  src/column_infos.cpp
  src/ssp_xml.cpp
  src/ssp_enumerations.cpp
  src/ssp_units.cpp
  src/ssp_parameters.cpp
  src/ssd_reader.cpp
  src/osp_reader.cpp
  src/ssp_archive.cpp
  src/ssp_scenario.cpp
)
target_include_directories(marops_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# The scene's hull is read, scaled and meshed with the seakeeping library (always built: see models/CMakeLists.txt).
target_link_libraries(marops_config PUBLIC marops_core marops_models_seakeeping nlohmann_json::nlohmann_json
  PRIVATE marops_fmi pugixml::pugixml)
# A component of type "fmu" is imported by marops_fmi (sim_core/fmi). SSP 1.0 system structures (.ssd, .ssp) are read
# with pugixml into scenario documents (ssd_reader, ssp_parameters, ssp_units: the XML; ssp_scenario: the document;
# ssp_archive: the .ssp, extracted by marops_fmi's cache); OSP-IS OspSystemStructure.xml files likewise (osp_reader).
