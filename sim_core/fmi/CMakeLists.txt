# marops_fmi: FMU import (FMI 2.0 and 3.0 Co-Simulation) as a component of the core. It unzips the FMU (libzip),
# reads modelDescription.xml (pugixml) and loads the platform binary (dlopen). The core knows nothing of FMI; the
# config layer creates an imported component for a scenario's "type": "fmu".
find_package(pugixml REQUIRED)
find_package(libzip REQUIRED)
add_library(marops_fmi
  src/archive.cpp
  src/description.cpp
  src/description_rules.cpp
  src/library.cpp
  src/fmu_component.cpp
  src/fmi2_component.cpp
  src/fmi3_component.cpp
  src/import.cpp
)
target_include_directories(marops_fmi PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(marops_fmi PUBLIC marops_core PRIVATE pugixml::pugixml libzip::zip ${CMAKE_DL_LIBS})
