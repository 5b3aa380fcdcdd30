# marops_fmi: FMU import (FMI 1.0, 2.0 and 3.0 Co-Simulation) as a component of the core. It unzips the FMU (libzip),
# reads modelDescription.xml (pugixml) and loads the platform binary (dlopen), in this process or, with process
# isolation, in the host executable marops-fmu-host (host/), over shared memory. The core knows nothing of FMI; the
# config layer creates an imported component for a scenario's "type": "fmu".
find_package(pugixml REQUIRED)
find_package(libzip REQUIRED)
add_library(marops_fmi
  src/archive.cpp
  src/description.cpp
  src/description_fmi1.cpp
  src/description_rules.cpp
  src/core_description.cpp
  src/library.cpp
  src/fmu_component.cpp
  src/fmi1_component.cpp
  src/fmi2_component.cpp
  src/fmi3_component.cpp
  src/channel.cpp
  src/host_process.cpp
  src/isolated_component.cpp
  src/import.cpp
)
target_include_directories(marops_fmi PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(marops_fmi PUBLIC marops_core PRIVATE pugixml::pugixml libzip::zip ${CMAKE_DL_LIBS})

# The host of isolated FMUs. Built into the folder of the marops executable, where an isolated import looks for it
# (next to the running program; MAROPS_FMU_HOST names another). Same compile and link flags as the rest (sanitizers
# included).
add_executable(marops-fmu-host host/host_main.cpp)
target_include_directories(marops-fmu-host PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(marops-fmu-host PRIVATE marops_fmi)
if(MAROPS_BUILD_SERVER)
  set_target_properties(marops-fmu-host PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/server)
endif()
