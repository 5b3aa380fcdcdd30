# marops_fmi_export: a native component exported as an FMI 2.0 Co-Simulation FMU (docs/fmi.md, "Exporting"). This
# library writes the FMU's modelDescription.xml from the component's declarations; it knows the core only.
add_library(marops_fmi_export
  src/model_description_writer.cpp
  src/export_guid.cpp
)
target_include_directories(marops_fmi_export PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(marops_fmi_export PUBLIC marops_core)
