add_library(marops_models_ocean spectrum.cpp wave_system.cpp directional_spectrum.cpp directional_components.cpp directional_estimate.cpp measured_waves.cpp environment.cpp wave_phasors.cpp register.cpp)
target_link_libraries(marops_models_ocean PUBLIC marops_core)
target_include_directories(marops_models_ocean PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../include)
