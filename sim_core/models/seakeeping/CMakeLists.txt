# Seakeeping library (no components): hull offsets and hydrostatics, hydrodynamic databases and their file formats,
# frequency-domain motions and the fluid-memory (radiation) state-space identification.
add_library(marops_models_seakeeping hull_offsets.cpp hydrostatics.cpp hull_scaling.cpp hull_sections.cpp
  hydro_database.cpp hydro_database_io.cpp wamit_io.cpp motion_rao.cpp hull_mesh.cpp hull_placement.cpp
  radiation_state_space.cpp radiation_fit.cpp restoring.cpp reference_point.cpp forward_speed.cpp)
target_link_libraries(marops_models_seakeeping PUBLIC marops_core)
target_include_directories(marops_models_seakeeping PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../include)
