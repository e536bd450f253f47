include(GoogleTest)

# tbeam_add_test(NAME LABEL sources... LIBS libs...)
function(tbeam_add_test name label)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main tbeam_options)
  target_compile_definitions(${name} PRIVATE
    TBEAM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" TBEAM_BINARY="$<TARGET_FILE:tbeam>")
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(core)
add_subdirectory(casefile)
add_subdirectory(analytic)
add_subdirectory(fem)
add_subdirectory(cli)
