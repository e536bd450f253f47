add_library(tbeam_verify src/resolved_case.cpp src/case_keys.cpp src/process.cpp src/sweep_plan.cpp src/sweep_points.cpp src/sweep_write.cpp src/sweep_point.cpp src/sweep_collect.cpp src/sweep_order.cpp src/sweep_files.cpp src/verification.cpp src/report.cpp src/report_junit.cpp src/study.cpp src/export_calculix.cpp
                         src/study_runner.cpp src/study_emit.cpp src/study_files.cpp src/study_report.cpp src/calculix_study.cpp src/xml_text.cpp src/summary.cpp src/figures.cpp src/closed_form.cpp
                         src/plots.cpp)
add_library(tbeam::verify ALIAS tbeam_verify)
target_include_directories(tbeam_verify PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(tbeam_verify PUBLIC tbeam_compare tbeam_interop tbeam_fem tbeam_analytic tbeam_casefile
                                          tbeam_core nlohmann_json::nlohmann_json
                                   PRIVATE fmt::fmt tbeam_options)
# The plot scripts: copied into the build tree where tbeam finds them relative
# to its executable, as in an install (TBEAM_PLOTS_FROM_BIN, plots.hpp); no
# source path is compiled in.
file(GLOB TBEAM_PLOT_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/plots/*.py)
foreach(f ${TBEAM_PLOT_FILES})
  get_filename_component(n ${f} NAME)
  configure_file(${f} ${TBEAM_BUILD_PLOTS_DIR}/${n} COPYONLY)
endforeach()
install(FILES ${TBEAM_PLOT_FILES} DESTINATION ${CMAKE_INSTALL_DATADIR}/tbeam/plots)
target_compile_definitions(tbeam_verify PRIVATE
  TBEAM_PYTHON="${TBEAM_PYTHON}"
  TBEAM_PLOTS_FROM_BIN="${TBEAM_PLOTS_FROM_BIN}"
  TBEAM_PLOTS_INSTALLED="${CMAKE_INSTALL_FULL_DATADIR}/tbeam/plots")
