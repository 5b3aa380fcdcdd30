add_library(marops_models_dp passive_observer.cpp dp_controller.cpp waypoint_provider.cpp allocator.cpp register.cpp)
target_link_libraries(marops_models_dp PUBLIC marops_core)
target_include_directories(marops_models_dp PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../include)
