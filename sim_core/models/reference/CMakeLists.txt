add_library(marops_models_reference mass_spring_damper.cpp signal_generator.cpp register.cpp)
target_link_libraries(marops_models_reference PUBLIC marops_core)
target_include_directories(marops_models_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../include)
