# marops_models: the native components. Each area is a folder with its own static library marops_models_<area>
# (sources listed in the folder's CMakeLists.txt). An area with components has a register.cpp defining the registration
# function declared in register.hpp; a library-only area (seakeeping, hydro) has none and is linked without it.
# marops_models links them all together with register_all.cpp.
set(MAROPS_MODEL_AREAS "reference;ocean;vessel;dp;propulsion;power;crane;seakeeping;hydro" CACHE STRING
    "Model areas to build (a partial list builds a subset, e.g. for working on one area)")
# The config layer meshes the scene's hull with seakeeping (components-free, core only), so it is always built.
if(NOT "seakeeping" IN_LIST MAROPS_MODEL_AREAS)
  list(APPEND MAROPS_MODEL_AREAS seakeeping)
endif()
add_library(marops_models register_all.cpp)
target_include_directories(marops_models PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(marops_models PUBLIC marops_core)
foreach(area IN LISTS MAROPS_MODEL_AREAS)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
    target_link_libraries(marops_models PUBLIC marops_models_${area})
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/register.cpp)
      string(TOUPPER ${area} area_upper)
      target_compile_definitions(marops_models PRIVATE MAROPS_HAS_AREA_${area_upper}=1)
    endif()
  endif()
endforeach()
