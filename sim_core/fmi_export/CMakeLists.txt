# marops_fmi_export: a native component exported as an FMI 2.0 Co-Simulation FMU (docs/fmi.md, "Exporting"). This
# library plans an export (modelDescription.xml from the component's declarations, resources/marops_component.json)
# and writes the FMU file (libzip); it knows the core only. The module marops_fmu below is the FMU's binary.
add_library(marops_fmi_export
  src/model_description_writer.cpp
  src/export_guid.cpp
)
target_include_directories(marops_fmi_export PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(marops_fmi_export PUBLIC marops_core)
find_package(libzip REQUIRED)
target_sources(marops_fmi_export PRIVATE src/component_spec.cpp src/state_bytes.cpp src/export_plan.cpp
  src/fmu_archive.cpp src/export_fmu.cpp)
target_link_libraries(marops_fmi_export PRIVATE nlohmann_json::nlohmann_json libzip::zip)

# The binary of an exported FMU (binaries/linux64/<modelIdentifier>.so; `marops export-fmu` copies it under that
# name): the FMI 2.0 functions over the native components. Only the fmi2* functions are exported (exports.map); the
# C++ runtime and CVODE are linked statically, so that the FMU needs only the C library of the machine it runs on.
add_library(marops_fmu MODULE
  fmu/fmi2_functions.cpp
  fmu/fmi2_unsupported.cpp
  fmu/exported_instance.cpp
  src/component_spec.cpp
  src/state_bytes.cpp
)
target_include_directories(marops_fmu PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR}/../fmi/src)
target_link_libraries(marops_fmu PRIVATE marops_models nlohmann_json::nlohmann_json)
target_compile_options(marops_fmu PRIVATE -fvisibility=hidden)
# SUNDIALS: marops_core links the shared CVODE (SUNDIALS::cvode); the module takes the whole static archive first
# (PIC, and it needs only libm), so that with --as-needed the shared one is left out.
# Under the sanitizers the C++ runtime stays shared: their runtimes are shared libraries anyway, and a static
# libstdc++ in a module allocates its exception emergency pool at dlopen and never frees it, which LeakSanitizer
# reports (72 704 bytes) when the importer unloads the FMU.
if(NOT (MAROPS_SANITIZE OR MAROPS_TSAN OR MAROPS_FUZZ))
  target_link_options(marops_fmu PRIVATE -static-libstdc++ -static-libgcc)
endif()
target_link_options(marops_fmu PRIVATE -Wl,-Bsymbolic
  -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/fmu/exports.map -Wl,--no-undefined -Wl,--as-needed
  "LINKER:--whole-archive,$<TARGET_FILE:SUNDIALS::cvode_static>,--no-whole-archive")
set_target_properties(marops_fmu PROPERTIES PREFIX "" POSITION_INDEPENDENT_CODE ON)
if(MAROPS_BUILD_SERVER)
  # Next to the marops executable, where `marops export-fmu` looks for it.
  set_target_properties(marops_fmu PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/server)
endif()
# The static libraries the module links are built position-independent (-fPIC rather than the toolchain's -fPIE,
# which a shared object cannot hold); SUNDIALS' static libraries are PIC already.
set(fmu_libraries marops_core marops_models)
foreach(area IN LISTS MAROPS_MODEL_AREAS)
  if(TARGET marops_models_${area})
    list(APPEND fmu_libraries marops_models_${area})
  endif()
endforeach()
set_target_properties(${fmu_libraries} PROPERTIES POSITION_INDEPENDENT_CODE ON)
