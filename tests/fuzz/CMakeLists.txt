# libFuzzer harnesses (MAROPS_FUZZ=ON, clang): one executable <name>_fuzz per reader of outside input, each linking
# only the library it exercises. Seed corpora are in corpus/<name>/; .ci/fuzz builds and runs them for a bounded time,
# bench/fuzz_long.sh for 10^7 executions each. The harnesses run from the source folder (paths in the inputs, such as a
# scenario's parameter sets, resolve against it).
set(marops_fuzzers protocol scenario sweep operation numeric_table directional_spectrum model_description
  system_structure)
set(protocol_libs marops_protocol)
set(scenario_libs marops_config marops_models)
set(sweep_libs marops_campaign_files)
set(operation_libs marops_campaign_files)
set(numeric_table_libs marops_core)
set(directional_spectrum_libs marops_models_ocean)
set(model_description_libs marops_fmi)
set(system_structure_libs marops_config)
foreach(name IN LISTS marops_fuzzers)
  add_executable(${name}_fuzz ${name}_fuzz.cpp)
  target_link_libraries(${name}_fuzz PRIVATE ${${name}_libs})
  target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
  list(APPEND marops_fuzz_targets ${name}_fuzz)
endforeach()
# The model-description reader's header is marops_fmi's own (src/), not part of its public interface.
target_include_directories(model_description_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/sim_core/fmi/src)
add_custom_target(marops_fuzzers DEPENDS ${marops_fuzz_targets})
