# The examples run as their users' CI would run them (docs/python.md).
# A FEniCSx user's model gated in-process (~15 s): label `external`, in the
# default run; skipped (77) without DOLFINx (python3-dolfinx).
add_test(NAME fenicsx_example
         COMMAND ${TBEAM_PYTHON_MODULE_INTERPRETER} ${CMAKE_CURRENT_SOURCE_DIR}/fenicsx_example.py
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(fenicsx_example PROPERTIES LABELS external TIMEOUT 900 SKIP_RETURN_CODE 77
  ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;TBEAM_SOURCE_DIR=${PROJECT_SOURCE_DIR};TBEAM_EXAMPLE_JIT_CACHE=${PROJECT_BINARY_DIR}/fenicsx-jit")
