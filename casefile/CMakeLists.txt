add_library(tbeam_casefile src/case.cpp src/case_text.cpp)
add_library(tbeam::casefile ALIAS tbeam_casefile)
target_include_directories(tbeam_casefile PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(tbeam_casefile PUBLIC tbeam_core PRIVATE toml11::toml11 fmt::fmt tbeam_options)
