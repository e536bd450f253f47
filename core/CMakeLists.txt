add_library(tbeam_core src/model.cpp src/options.cpp src/output.cpp src/range.cpp src/json.cpp
                       src/input.cpp src/text.cpp
                       src/physical_input.cpp src/train.cpp)
add_library(tbeam::core ALIAS tbeam_core)
target_include_directories(tbeam_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(tbeam_core PUBLIC fmt::fmt nlohmann_json::nlohmann_json Eigen3::Eigen PRIVATE tbeam_options)
