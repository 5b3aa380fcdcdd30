# Shared test helpers. marops_allocation_counter replaces the global operator new/delete to count heap allocations;
# link it (an object library) only into executables that test the allocation-free step loop.
add_library(marops_allocation_counter OBJECT allocation_counter.cpp)
target_include_directories(marops_allocation_counter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
