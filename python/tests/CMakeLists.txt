# The Python module's tests: pytest (Debian's python3-pytest) on the package built in
# ${PROJECT_BINARY_DIR}/python, with the tools of the same build for the parity checks. One
# ctest entry per test file so that they run in parallel; the thread timings run alone.
execute_process(COMMAND "${Python_EXECUTABLE}" -c "import pytest"
  RESULT_VARIABLE ddc_pytest_missing OUTPUT_QUIET ERROR_QUIET)
if(NOT ddc_pytest_missing EQUAL 0)
  message(STATUS "ddcodec: Python tests not registered (needs pytest: Debian python3-pytest)")
  return()
endif()

set(ddc_python_test_environment
  "PYTHONPATH=${PROJECT_BINARY_DIR}/python"
  "DDC_APPS_DIR=${PROJECT_BINARY_DIR}/apps"
  "PYTHONDONTWRITEBYTECODE=1")
foreach(test_file IN ITEMS test_tools_parity test_arrays test_attributes test_threads test_errors
    test_example test_documentation)
  add_test(NAME python_${test_file}
    COMMAND "${Python_EXECUTABLE}" -m pytest -q -p no:cacheprovider
      "${CMAKE_CURRENT_SOURCE_DIR}/${test_file}.py"
    WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties(python_${test_file} PROPERTIES
    LABELS "python;unit" ENVIRONMENT "${ddc_python_test_environment}" TIMEOUT 600)
endforeach()
# Timings compare one thread with two: they need both cores to themselves.
set_tests_properties(python_test_threads PROPERTIES RUN_SERIAL TRUE)

# pip install . from the source tree into a fresh virtual environment, offline (--no-index):
# setup.py reuses this build's extension (DDC_CMAKE_BUILD_DIR) so the test takes seconds;
# scripts/check-pip-install.sh documents the full build.
add_test(NAME python_pip_install
  COMMAND bash "${PROJECT_SOURCE_DIR}/scripts/check-pip-install.sh" "${Python_EXECUTABLE}"
    "${PROJECT_BINARY_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/pip-venv"
  WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(python_pip_install PROPERTIES LABELS "python;install" TIMEOUT 900)
