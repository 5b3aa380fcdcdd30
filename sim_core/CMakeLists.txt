# marops_core: time, variables, components, CVODE integrator, system, execution, observers, pacer. It knows nothing
# of files: scenarios are read by the config layer above it (config/).
add_library(marops_core
  src/error.cpp
  src/variable.cpp
  src/declared_state.cpp
  src/native_component.cpp
  src/cvode_integrator.cpp
  src/serial_vector_ops.cpp
  src/continuous_component.cpp
  src/system.cpp
  src/suggest.cpp
  src/command.cpp
  src/observer.cpp
  src/csv_writer.cpp
  src/pacer.cpp
  src/execution.cpp
  src/registry.cpp
  src/math/dft.cpp
  src/math/percentile.cpp
  src/math/distributions.cpp
  src/numeric_table.cpp
  src/number_text.cpp
)
target_include_directories(marops_core PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}/include
  ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(marops_core PUBLIC Eigen3::Eigen Threads::Threads
  PRIVATE SUNDIALS::cvode)

add_subdirectory(models)
add_subdirectory(fmi)
add_subdirectory(fmi_export)
add_subdirectory(config)
