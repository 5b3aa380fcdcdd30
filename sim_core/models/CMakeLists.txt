# marops_models: the native components. Each area is a folder with its own static library marops_models_<area>
# (sources listed in the folder's CMakeLists.txt) and a registration function declared in register.hpp; an area of pure
# numerics without components (hydro) has none, and register_all.cpp calls only the areas it knows.
# marops_models links them all together with register_all.cpp.
set(MAROPS_MODEL_AREAS "reference;ocean;vessel;dp;propulsion;power;crane;hydro" CACHE STRING
    "Model areas to build (a partial list builds a subset, e.g. for working on one area)")
add_library(marops_models register_all.cpp)
target_include_directories(marops_models PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(marops_models PUBLIC marops_core)
foreach(area IN LISTS MAROPS_MODEL_AREAS)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
    target_link_libraries(marops_models PUBLIC marops_models_${area})
    string(TOUPPER ${area} area_upper)
    target_compile_definitions(marops_models PRIVATE MAROPS_HAS_AREA_${area_upper}=1)
  endif()
endforeach()
