# tbeam: verification suite for an infinite Timoshenko beam on a viscoelastic
# foundation under a harmonic moving load (closed form vs. fixed-frame FE).
cmake_minimum_required(VERSION 3.20)
project(tbeam VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TBEAM_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(TBEAM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(TBEAM_BUILD_BENCH "Build the Google Benchmark programs under bench/" ON)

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
add_subdirectory(compare)
add_subdirectory(cli)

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
