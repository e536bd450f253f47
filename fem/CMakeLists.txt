find_package(SUNDIALS 6 REQUIRED)
add_library(tbeam_fem src/element.cpp src/beam.cpp src/newmark.cpp src/ida_solver.cpp src/first_order.cpp src/nvector_kernels.cpp src/moving_load.cpp)
add_library(tbeam::fem ALIAS tbeam_fem)
target_include_directories(tbeam_fem PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tbeam_fem PUBLIC tbeam_core Eigen3::Eigen
  PRIVATE SUNDIALS::ida_shared SUNDIALS::sunlinsolklu_shared SUNDIALS::sunmatrixsparse_shared
          SUNDIALS::nvecserial_shared fmt::fmt tbeam_options)
