include(GoogleTest)

# tbeam_add_test(NAME LABEL sources... LIBS libs...)
function(tbeam_add_test name label)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main tbeam_options tbeam_test_support)
  set_target_properties(${name} PROPERTIES TBEAM_SANITIZE_O0 ON)  # cmake/warnings.cmake
  target_compile_definitions(${name} PRIVATE
    TBEAM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" TBEAM_BINARY="$<TARGET_FILE:tbeam>")
  # The plot scripts as the build tree holds them (verify/plots.hpp): a test
  # executable is not beside them as tbeam is.
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60
    ENVIRONMENT "TBEAM_PLOTS_DIR=${TBEAM_BUILD_PLOTS_DIR}")
  if(label STREQUAL "unit")
    add_dependencies(tbeam_unit_tests ${name})
  endif()
endfunction()

# Every executable of the `unit` tests and tbeam (which the CLI tests run), as
# one target, so `cmake --build --target tbeam_unit_tests` builds them in
# parallel (scripts/sanitize.sh).
add_custom_target(tbeam_unit_tests)
add_dependencies(tbeam_unit_tests tbeam)

add_subdirectory(core)
add_subdirectory(casefile)
add_subdirectory(analytic)
add_subdirectory(fem)
add_subdirectory(interop)
add_subdirectory(compare)
add_subdirectory(verify)
add_subdirectory(cli)
add_subdirectory(package)
if(TBEAM_PYTHON_MODULE)
  add_subdirectory(python)
  add_subdirectory(examples)
endif()

# Every bundled case is a cross-validation: `tbeam verify CASE` must exit 0.
# Cases tagged "long" (case.tags) also carry the label `long` and stay out of
# the default run (scripts/test.sh runs ctest -LE long); `ctest -L verification`
# runs them all.
file(GLOB TBEAM_CASES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/cases/*.toml)
foreach(case_file ${TBEAM_CASES})
  get_filename_component(stem ${case_file} NAME_WE)
  file(STRINGS ${case_file} long_tag REGEX "^tags *= *\"[^\"]*long")
  set(labels verification)
  if(long_tag)
    list(APPEND labels long)
  endif()
  add_test(NAME verify_${stem} COMMAND tbeam verify ${case_file} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(verify_${stem} PROPERTIES LABELS "${labels}" ENVIRONMENT "CI=1" TIMEOUT 600)
endforeach()
