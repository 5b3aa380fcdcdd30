add_library(marops_models_vessel vessel_model.cpp vessel_setup.cpp vessel_dynamics.cpp vessel_waves.cpp vessel_wind.cpp
  vessel_point_loads.cpp vessel_hydro_database.cpp force_rao.cpp register.cpp)
target_link_libraries(marops_models_vessel PUBLIC marops_core marops_models_ocean marops_models_seakeeping)
target_include_directories(marops_models_vessel PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../include)
