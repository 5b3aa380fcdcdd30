add_library(marops_models_power power_plant.cpp register.cpp)
target_link_libraries(marops_models_power PUBLIC marops_core)
target_include_directories(marops_models_power PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../include)
