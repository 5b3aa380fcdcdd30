# Result files (docs/results.md): `marops run --format hdf5` and `marops sweep --format hdf5` end to end, read back with
# the HDF5 C API against the CSV of the same run (built and run without HDF5 too: then they check the refusal and
# skip), the dataset-name mapping, and an h5py reader as a second tool (skipped without python3-h5py).
if(TARGET marops)
  marops_add_test(test_results_cli SOURCES run_hdf5_test.cpp sweep_hdf5_test.cpp LIBS marops_core LABELS "cli;results")
  target_compile_definitions(test_results_cli PRIVATE MAROPS_BIN="$<TARGET_FILE:marops>")
  target_include_directories(test_results_cli PRIVATE ${PROJECT_SOURCE_DIR}/tests/cli)
  add_dependencies(test_results_cli marops)
  if(TARGET marops_hdf5)
    target_link_libraries(test_results_cli PRIVATE marops_hdf5)
  endif()
endif()

if(TARGET marops_hdf5)
  marops_add_test(test_results_hdf5 SOURCES dataset_name_test.cpp LIBS marops_app marops_hdf5 LABELS results)
endif()

# The h5py reader: the first python3 that imports h5py (Debian's python3-h5py is for /usr/bin/python3, which another
# python3 first on PATH may not see); without one the test is registered as skipped.
if(TARGET marops)
  find_package(Python3 COMPONENTS Interpreter)
  set(MAROPS_H5PY_PYTHON "")
  foreach(candidate IN ITEMS ${Python3_EXECUTABLE} /usr/bin/python3)
    if(NOT MAROPS_H5PY_PYTHON AND EXISTS "${candidate}")
      execute_process(COMMAND ${candidate} -c "import h5py" RESULT_VARIABLE no_h5py OUTPUT_QUIET ERROR_QUIET)
      if(no_h5py EQUAL 0)
        set(MAROPS_H5PY_PYTHON ${candidate})
      endif()
    endif()
  endforeach()
  if(NOT TARGET marops_hdf5)
    add_test(NAME results.h5py_reader COMMAND sh -c "echo 'SKIP: marops was built without HDF5'; exit 77")
  elseif(MAROPS_H5PY_PYTHON)
    add_test(NAME results.h5py_reader
             COMMAND ${MAROPS_H5PY_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/read_results.py $<TARGET_FILE:marops>
                     ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
  else()
    add_test(NAME results.h5py_reader COMMAND sh -c "echo 'SKIP: no python3 with h5py (python3-h5py)'; exit 77")
  endif()
  set_tests_properties(results.h5py_reader PROPERTIES LABELS "cli;results" SKIP_RETURN_CODE 77 TIMEOUT 120)
  add_dependencies(marops_tests marops)
endif()
