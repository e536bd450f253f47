# A project outside tbeam's tree that uses an installed tbeam (tests/package).
cmake_minimum_required(VERSION 3.20)
project(tbeam_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(tbeam 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE tbeam::tbeam)
