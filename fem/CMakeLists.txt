find_package(SUNDIALS 6 REQUIRED)
# KLU (SuiteSparse) directly, for the n x n reduced Newton system (first_order.hpp).
find_path(KLU_INCLUDE_DIR klu.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(KLU_LIBRARY klu REQUIRED)
add_library(tbeam_fem src/element.cpp src/beam.cpp src/newmark.cpp src/ida_solver.cpp src/first_order.cpp src/nvector_kernels.cpp src/options.cpp src/moving_load.cpp)
add_library(tbeam::fem ALIAS tbeam_fem)
target_include_directories(tbeam_fem PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${KLU_INCLUDE_DIR})
target_link_libraries(tbeam_fem PUBLIC tbeam_core Eigen3::Eigen
  PRIVATE SUNDIALS::ida_shared SUNDIALS::sunlinsolklu_shared SUNDIALS::sunmatrixsparse_shared
          SUNDIALS::nvecserial_shared ${KLU_LIBRARY} fmt::fmt tbeam_options)
# The planner (fem/src/plan/: one file per rule family, plan() in planner.cpp)
# and the run (moving_load.cpp: the observer, the drivers).
target_sources(tbeam_fem PRIVATE
  src/plan/scales.cpp src/plan/mesh.cpp src/plan/layers.cpp src/plan/time_rules.cpp
  src/plan/limits.cpp src/plan/cost.cpp src/plan/buffer_probe.cpp src/plan/planner.cpp
  src/observer.cpp
  src/steady_monitor.cpp src/moving_frame_start.cpp src/wave_filter.cpp src/drive_newmark.cpp src/drive_ida.cpp)
