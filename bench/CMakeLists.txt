# Each bench/bench_<name>.cpp is one Google Benchmark executable linked against the models (figures only; never
# pass/fail). Run them from the build folder (build/bench/bench_NAME). bench_fmu steps the Counter FMU that
# tests/fmi builds (in process and isolated), so it is built with the tests only.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src IN LISTS bench_sources)
  get_filename_component(name ${src} NAME_WE)
  if(name STREQUAL "bench_fmu" AND NOT TARGET marops_test_fmus)
    continue()
  endif()
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE marops_models marops_config benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE MAROPS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
if(TARGET bench_fmu)
  target_link_libraries(bench_fmu PRIVATE marops_fmi)
  add_dependencies(bench_fmu marops_test_fmus marops-fmu-host)
  target_compile_definitions(bench_fmu PRIVATE MAROPS_BENCH_FMU_DEFAULT="${CMAKE_BINARY_DIR}/tests/fmi/test_fmus/Counter.fmu"
    MAROPS_BENCH_FMU_HOST="$<TARGET_FILE:marops-fmu-host>")
endif()
