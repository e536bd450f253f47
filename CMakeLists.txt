# tbeam: verification suite for an infinite Timoshenko beam on a viscoelastic
# foundation under a harmonic moving load (closed form vs. fixed-frame FE).
cmake_minimum_required(VERSION 3.20)
project(tbeam VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The static libraries also link into the Python module (a shared object).
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TBEAM_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(TBEAM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(TBEAM_BUILD_BENCH "Build the Google Benchmark programs under bench/" ON)
option(TBEAM_FUZZ "Also build the libFuzzer targets (tests/fuzz), every target instrumented; needs clang" OFF)

if(TBEAM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "TBEAM_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Every library instrumented for coverage and checked by the sanitizers;
  # float-cast-overflow catches a double too large for the integer it is cast to.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined,float-cast-overflow
                      -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined,float-cast-overflow)
  # The tests build in the same tree (scripts/sanitize.sh runs them there, on
  # the libraries the fuzz targets already compiled); benchmarks do not.
  set(TBEAM_BUILD_BENCH OFF)
endif()

include(GNUInstallDirs)
# The plot scripts relative to the executable, as an install lays them out
# (bin/ and share/tbeam/plots), and where the build tree copies them so that
# build/cli/tbeam finds them the same way (verify/plots.hpp).
file(RELATIVE_PATH TBEAM_PLOTS_FROM_BIN "/${CMAKE_INSTALL_BINDIR}" "/${CMAKE_INSTALL_DATADIR}/tbeam/plots")
get_filename_component(TBEAM_BUILD_PLOTS_DIR "${PROJECT_BINARY_DIR}/cli/${TBEAM_PLOTS_FROM_BIN}" ABSOLUTE)
include(cmake/warnings.cmake)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(toml11 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# Python with matplotlib for figures. Debian's interpreter carries
# python3-matplotlib; a pyenv shim earlier on PATH usually does not.
find_program(TBEAM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT TBEAM_PYTHON)
  find_program(TBEAM_PYTHON NAMES python3)
endif()

add_subdirectory(core)
add_subdirectory(casefile)
add_subdirectory(analytic)
add_subdirectory(fem)
add_subdirectory(interop)
add_subdirectory(compare)
add_subdirectory(verify)
if(TBEAM_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)
endif()
add_subdirectory(cli)
if(NOT TBEAM_SANITIZE AND NOT TBEAM_FUZZ)  # an instrumented module would need the runtime preloaded
  add_subdirectory(python)
endif()
include(cmake/install.cmake)
if(TBEAM_SANITIZE)
  # cmake/warnings.cmake: these compile at -O0 in the sanitizer build
  set_target_properties(tbeam_casefile tbeam_verify tbeam PROPERTIES TBEAM_SANITIZE_O0 ON)
endif()

# The paper's rail as the tests and benchmarks build it (not installed).
add_library(tbeam_test_support INTERFACE)
target_include_directories(tbeam_test_support INTERFACE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(tbeam_test_support INTERFACE tbeam_core)

if(TBEAM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(TBEAM_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  endif()
endif()
