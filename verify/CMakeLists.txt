add_library(tbeam_verify src/resolved_case.cpp src/case_keys.cpp src/process.cpp src/sweep_plan.cpp src/sweep_point.cpp src/sweep_collect.cpp src/sweep_files.cpp src/verification.cpp src/report.cpp src/study.cpp
                         src/study_runner.cpp src/study_emit.cpp src/summary.cpp src/figures.cpp src/closed_form.cpp
                         src/plots.cpp)
add_library(tbeam::verify ALIAS tbeam_verify)
target_include_directories(tbeam_verify PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tbeam_verify PUBLIC tbeam_compare tbeam_fem tbeam_analytic tbeam_casefile
                                          tbeam_core nlohmann_json::nlohmann_json
                                   PRIVATE fmt::fmt tbeam_options)
target_compile_definitions(tbeam_verify PRIVATE
  TBEAM_PYTHON="${TBEAM_PYTHON}"
  TBEAM_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/plots/paper_figures.py"
  TBEAM_VERIFY_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/plots/verify_report.py"
  TBEAM_SWEEP_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/plots/sweep_map.py")
