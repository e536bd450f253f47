add_library(tbeam_analytic
  src/coefficients.cpp src/quartic.cpp src/wave_numbers.cpp src/stiffness.cpp
  src/response.cpp src/critical.cpp src/wavenumber_integral.cpp src/train_response.cpp)
add_library(tbeam::analytic ALIAS tbeam_analytic)
target_include_directories(tbeam_analytic PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(tbeam_analytic PUBLIC tbeam_core Eigen3::Eigen PRIVATE fmt::fmt tbeam_options)
