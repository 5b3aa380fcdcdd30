# Each bench/bench_<name>.cpp is one Google Benchmark executable linked against the models (figures only; never
# pass/fail). Run them with scripts/bench.sh or directly from the build folder.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src IN LISTS bench_sources)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE marops_models marops_config benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE MAROPS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
