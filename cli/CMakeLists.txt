add_executable(tbeam main.cpp commands.cpp commands_fem.cpp commands_compare.cpp figures.cpp)
target_link_libraries(tbeam PRIVATE tbeam_compare tbeam_analytic tbeam_fem tbeam_casefile tbeam_core CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json tbeam_options)
target_compile_definitions(tbeam PRIVATE
  TBEAM_VERSION="${PROJECT_VERSION}"
  TBEAM_PYTHON="${TBEAM_PYTHON}"
  TBEAM_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/plots/paper_figures.py"
  TBEAM_VERIFY_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/plots/verify_report.py")
