add_library(marops_models_propulsion thruster.cpp thruster_drive.cpp register.cpp)
target_link_libraries(marops_models_propulsion PUBLIC marops_core)
target_include_directories(marops_models_propulsion PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../include)
