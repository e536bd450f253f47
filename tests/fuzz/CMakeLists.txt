# libFuzzer targets (TBEAM_FUZZ=ON, clang only): the case parser with --set
# overrides and the modules' options filled from it, the --fe-results reader, the CalculiX readers,
# the range parser and a sweep directory's manifest and point results, built with
# AddressSanitizer + UndefinedBehaviorSanitizer (+ float-cast-overflow).
# CTest label `fuzz`: each target runs for TBEAM_FUZZ_SECONDS from its seed
# corpus (cases/*.toml, tests/fuzz/seeds/); a crash, a hang (> 10 s on one
# input), a leak or a sanitizer report fails the test. scripts/fuzz.sh builds
# and runs them; docs/verification.md gives the measured input counts.
set(TBEAM_FUZZ_SECONDS 20 CACHE STRING "seconds each fuzz target runs under ctest -L fuzz")
set(TBEAM_FUZZ_SEED 1 CACHE STRING "libFuzzer -seed (fixed, so a CI run is repeatable)")

foreach(target fuzz_case fuzz_fe_results fuzz_calculix fuzz_range fuzz_sweep)
  add_executable(${target} ${target}.cpp)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_case PRIVATE tbeam_verify tbeam_casefile tbeam_core)
target_link_libraries(fuzz_fe_results PRIVATE tbeam_interop tbeam_compare tbeam_core)
target_link_libraries(fuzz_calculix PRIVATE tbeam_interop tbeam_compare tbeam_core)
target_link_libraries(fuzz_range PRIVATE tbeam_core)
target_link_libraries(fuzz_sweep PRIVATE tbeam_verify tbeam_core)
target_include_directories(fuzz_sweep PRIVATE ${PROJECT_SOURCE_DIR}/verify/src)  # the module's readers

# Seeds: the bundled cases (with a few overrides appended) for the parser.
set(case_seeds ${CMAKE_CURRENT_BINARY_DIR}/seeds/case)
file(MAKE_DIRECTORY ${case_seeds})
file(GLOB case_files ${PROJECT_SOURCE_DIR}/cases/*.toml)
foreach(f ${case_files})
  get_filename_component(stem ${f} NAME_WE)
  file(READ ${f} text)
  file(WRITE ${case_seeds}/${stem}.toml "${text}")
  file(WRITE ${case_seeds}/${stem}_set.toml
       "${text}\n%%\nload.v=450\nfoundation.cd=1e3\nfem.dt=1e-4\nbeam.nu=0.3\n")
endforeach()

foreach(target fuzz_case fuzz_fe_results fuzz_calculix fuzz_range fuzz_sweep)
  set(corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus/${target})
  file(MAKE_DIRECTORY ${corpus} ${CMAKE_CURRENT_BINARY_DIR}/findings)
  if(target STREQUAL fuzz_case)
    # every input a run of this target ever crashed on is replayed each run
    set(seeds ${case_seeds} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/case)
  elseif(target STREQUAL fuzz_fe_results)
    set(seeds ${CMAKE_CURRENT_SOURCE_DIR}/seeds/fe_results)
  elseif(target STREQUAL fuzz_calculix)
    set(seeds ${CMAKE_CURRENT_SOURCE_DIR}/seeds/calculix ${CMAKE_CURRENT_SOURCE_DIR}/regressions/calculix)
  elseif(target STREQUAL fuzz_sweep)
    set(seeds ${CMAKE_CURRENT_SOURCE_DIR}/seeds/sweep)
  else()
    set(seeds ${CMAKE_CURRENT_SOURCE_DIR}/seeds/range)
  endif()
  add_test(NAME ${target}
           COMMAND ${target} -max_total_time=${TBEAM_FUZZ_SECONDS} -timeout=10
                   -rss_limit_mb=2048 -print_final_stats=1 -seed=${TBEAM_FUZZ_SEED}
                   -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/findings/${target}- ${corpus} ${seeds})
  set_tests_properties(${target} PROPERTIES LABELS fuzz TIMEOUT 600)
endforeach()
