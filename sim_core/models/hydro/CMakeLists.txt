# Sectional hydrodynamics and strip theory (docs/models/hydrodynamics.md): pure numerics, no components to register.
# hull_database.cpp turns a hull offsets table into a seakeeping HydroDatabase (hydro depends on seakeeping).
add_library(marops_models_hydro special_functions.cpp green_function.cpp section.cpp section_bem.cpp lewis.cpp
  multipole.cpp strip_theory.cpp roll_damping.cpp hull_database.cpp)
target_link_libraries(marops_models_hydro PUBLIC marops_core marops_models_seakeeping)
target_include_directories(marops_models_hydro PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../include)
