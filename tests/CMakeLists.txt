# Each folder under tests/ holds one area's tests with its own CMakeLists.txt (one test executable per area, one test
# file per source file). marops_add_test(NAME SOURCES... LIBS ...) registers a GoogleTest executable with CTest.
# The target marops_tests builds what the registered tests run: their executables and what those depend on, and the
# marops binary where a test runs it (CI's ThreadSanitizer stage builds only this, for its two areas).
add_custom_target(marops_tests)
function(marops_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  # With CMAKE_UNITY_BUILD (CI) an executable's test files are batched into unity sources like the libraries, so
  # GoogleTest, Eigen and nlohmann-json are compiled once per batch, not once per file. So the file-local names of the
  # files of one executable differ (a clash is a redefinition error in CI; helpers two files share belong in the
  # area's header), and a fixture in a file's anonymous namespace has its TEST_Fs in that namespace too (GCC's
  # -Wsubobject-linkage takes a batched file for a header and refuses a test class outside it derived from the
  # fixture). A one-file executable has nothing to batch and is compiled as it is.
  list(LENGTH ARG_SOURCES source_count)
  if(source_count EQUAL 1)
    set_target_properties(${name} PROPERTIES UNITY_BUILD OFF)
  endif()
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE MAROPS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${ARG_LABELS}")
  add_dependencies(marops_tests ${name})
endfunction()

# marops_add_node_test(NAME SCRIPT script.mjs LABEL label [ENVIRONMENT VAR=value...]) registers a Node test of a real
# `marops serve` (tests/common/serve.mjs starts it): node runs SCRIPT from the source tree with MAROPS_BIN set, one
# such test at a time; exit code 77 is a skip. Without the marops target there is nothing to test against; without
# node the test is registered as skipped.
function(marops_add_node_test name)
  cmake_parse_arguments(ARG "" "SCRIPT;LABEL" "ENVIRONMENT" ${ARGN})
  if(NOT TARGET marops)
    return()
  endif()
  find_program(MAROPS_NODE node)
  if(MAROPS_NODE)
    add_test(NAME ${name} COMMAND ${MAROPS_NODE} ${ARG_SCRIPT} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  else()
    add_test(NAME ${name} COMMAND sh -c "echo 'SKIP: node not found'; exit 77")
  endif()
  add_dependencies(marops_tests marops)
  set(environment "MAROPS_BIN=$<TARGET_FILE:marops>" ${ARG_ENVIRONMENT})
  set_tests_properties(${name} PROPERTIES
    ENVIRONMENT "${environment}"
    LABELS ${ARG_LABEL}
    SKIP_RETURN_CODE 77
    TIMEOUT 300
    RUN_SERIAL TRUE)
endfunction()

file(GLOB test_areas LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir IN LISTS test_areas)
  get_filename_component(area ${dir} NAME)
  if(area STREQUAL "fuzz")
    continue()  # the libFuzzer harnesses, built only with MAROPS_FUZZ (top-level CMakeLists.txt)
  endif()
  if(MAROPS_TEST_AREAS AND NOT area IN_LIST MAROPS_TEST_AREAS AND NOT area STREQUAL "common")
    continue()
  endif()
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
