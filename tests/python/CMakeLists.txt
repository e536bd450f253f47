# The Python module's pytest suite (docs/python.md), run by Debian's
# interpreter on the build tree's package; it compares with the CLI (tbeam).
execute_process(COMMAND ${TBEAM_PYTHON_MODULE_INTERPRETER} -c "import pytest"
                RESULT_VARIABLE TBEAM_NO_PYTEST OUTPUT_QUIET ERROR_QUIET)
if(TBEAM_NO_PYTEST)
  # Never a silent skip: the test exists and fails, saying why.
  add_test(NAME python_pytest
           COMMAND ${TBEAM_PYTHON_MODULE_INTERPRETER} -c
                   "import sys; sys.exit('pytest is not installed for ${TBEAM_PYTHON_MODULE_INTERPRETER} (python3-pytest)')")
  set_tests_properties(python_pytest PROPERTIES LABELS unit)
  return()
endif()
add_test(NAME python_pytest
         COMMAND ${TBEAM_PYTHON_MODULE_INTERPRETER} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(python_pytest PROPERTIES LABELS unit TIMEOUT 600 ENVIRONMENT
  "PYTHONPATH=${PROJECT_BINARY_DIR}/python;TBEAM_SOURCE_DIR=${PROJECT_SOURCE_DIR};TBEAM_BINARY=$<TARGET_FILE:tbeam>;TBEAM_PLOTS_DIR=${TBEAM_BUILD_PLOTS_DIR}")
