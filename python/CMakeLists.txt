# tbeam's Python module (docs/python.md): pybind11 bindings of the C++ library
# (never the executable) as the package `tbeam`, for Debian's interpreter
# (TBEAM_PYTHON, /usr/bin/python3: the one with NumPy). Built when pybind11 and
# that interpreter's headers are found (scripts/install-deps.sh installs
# both); the build tree's package is <build>/python/tbeam, so
# PYTHONPATH=<build>/python imports it.
option(TBEAM_BUILD_PYTHON "Build the Python module (needs pybind11-dev, python3-dev)" ON)
if(NOT TBEAM_BUILD_PYTHON)
  return()
endif()
if(TBEAM_PYTHON AND NOT DEFINED Python_EXECUTABLE)
  set(Python_EXECUTABLE ${TBEAM_PYTHON})
endif()
find_package(Python COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
if(Python_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
if(NOT Python_FOUND OR NOT pybind11_FOUND)
  message(STATUS "tbeam: the Python module is not built (pybind11 or ${Python_EXECUTABLE}'s "
                 "headers not found; scripts/install-deps.sh installs them)")
  set(TBEAM_PYTHON_MODULE OFF PARENT_SCOPE)
  return()
endif()
set(TBEAM_PYTHON_MODULE ON PARENT_SCOPE)
set(TBEAM_PYTHON_MODULE_INTERPRETER ${Python_EXECUTABLE} PARENT_SCOPE)  # tests/python runs it

pybind11_add_module(tbeam_python MODULE src/module.cpp src/errors.cpp src/case.cpp
                    src/closed_form.cpp src/fem.cpp src/verify.cpp src/arrays.cpp)
target_link_libraries(tbeam_python PRIVATE tbeam_verify tbeam_options fmt::fmt
                                           nlohmann_json::nlohmann_json)
set(TBEAM_PYTHON_BUILD_DIR ${PROJECT_BINARY_DIR}/python/tbeam)
set_target_properties(tbeam_python PROPERTIES OUTPUT_NAME _tbeam
                                              LIBRARY_OUTPUT_DIRECTORY ${TBEAM_PYTHON_BUILD_DIR})
set(TBEAM_PYTHON_SOURCES tbeam/__init__.py tbeam/errors.py tbeam/_values.py)
foreach(f ${TBEAM_PYTHON_SOURCES})
  configure_file(${f} ${PROJECT_BINARY_DIR}/python/${f} COPYONLY)
endforeach()
configure_file(tbeam/_build.py.in ${TBEAM_PYTHON_BUILD_DIR}/_build.py @ONLY)

# The interpreter's own layout under the install prefix (posix_prefix:
# lib/python3.X/site-packages), so PYTHONPATH=<prefix>/<dir> imports it.
execute_process(
  COMMAND ${Python_EXECUTABLE} -c
          "import sysconfig; print(sysconfig.get_path('platlib', 'posix_prefix', vars={'platbase': '.', 'base': '.'}))"
  OUTPUT_VARIABLE TBEAM_PYTHON_SITE OUTPUT_STRIP_TRAILING_WHITESPACE)
string(REGEX REPLACE "^\\./" "" TBEAM_PYTHON_SITE "${TBEAM_PYTHON_SITE}")
set(TBEAM_PYTHON_INSTALL_DIR ${TBEAM_PYTHON_SITE} CACHE STRING
    "Where `cmake --install` puts the package tbeam, relative to the prefix")
install(TARGETS tbeam_python LIBRARY DESTINATION ${TBEAM_PYTHON_INSTALL_DIR}/tbeam)
install(FILES ${TBEAM_PYTHON_SOURCES} ${TBEAM_PYTHON_BUILD_DIR}/_build.py
        DESTINATION ${TBEAM_PYTHON_INSTALL_DIR}/tbeam)
