add_library(tbeam_compare src/metrics.cpp src/gate.cpp src/external.cpp src/convergence.cpp src/order_gate.cpp src/sensitivity.cpp src/verify.cpp src/options.cpp)
add_library(tbeam::compare ALIAS tbeam_compare)
target_include_directories(tbeam_compare PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(tbeam_compare PUBLIC tbeam_core tbeam_analytic tbeam_fem tbeam_interop PRIVATE fmt::fmt tbeam_options)
