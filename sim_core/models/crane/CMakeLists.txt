add_library(marops_models_crane crane_kinematics.cpp crane.cpp crane_actuators.cpp crane_motion.cpp crane_payload.cpp
  crane_outputs.cpp crane_load_chart.cpp compensation.cpp register.cpp)
target_link_libraries(marops_models_crane PUBLIC marops_core)
target_include_directories(marops_models_crane PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../include)
