# The Python module's tests (pytest; label unit): describe, run a scenario and a case on the
# small test track (its reduced model from the results sample's cache: seconds), read the
# results from CSV and HDF5 folders, the HDF5 layout through h5py. Reported as skipped, with
# the reason, when the module was not built or the interpreter lacks pytest or NumPy.
set(_python_skip "")
if(NOT TRACKBED_PYTHON_MODULE)
  set(_python_skip "the Python module was not built: ${TRACKBED_PYTHON_MISSING}")
else()
  execute_process(COMMAND ${TRACKBED_PYTHON} -c "import pytest, numpy"
    RESULT_VARIABLE _python_has_pytest OUTPUT_QUIET ERROR_QUIET)
  if(NOT _python_has_pytest EQUAL 0)
    set(_python_skip "${TRACKBED_PYTHON} cannot import pytest and numpy (python3-pytest, python3-numpy)")
  endif()
endif()

if(_python_skip)
  add_test(NAME test_python_module COMMAND sh -c "echo 'skipped: ${_python_skip}'; exit 77")
  set_tests_properties(test_python_module PROPERTIES LABELS unit SKIP_RETURN_CODE 77)
  return()
endif()

add_test(NAME test_python_module
  COMMAND ${TRACKBED_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(test_python_module PROPERTIES LABELS unit TIMEOUT 300
  FIXTURES_REQUIRED results_sample
  ENVIRONMENT "PYTHONPATH=${TRACKBED_PYTHON_PATH};TRACKBED_SOURCE_DIR=${PROJECT_SOURCE_DIR};TRACKBED_CLI=$<TARGET_FILE:trackbed>;TRACKBED_RESULTS_SAMPLE=${PROJECT_BINARY_DIR}/tests/unit/framework/results-sample;TRACKBED_TEST_SCRATCH=${CMAKE_CURRENT_BINARY_DIR}/scratch")
