add_executable(tbeam main.cpp commands.cpp commands_summary.cpp commands_fem.cpp commands_compare.cpp commands_sweep.cpp commands_export.cpp figures.cpp)
target_sources(tbeam PRIVATE progress.cpp)  # the FE progress sink (fem::ProgressSink)
target_link_libraries(tbeam PRIVATE tbeam_verify tbeam_compare tbeam_analytic tbeam_fem tbeam_casefile tbeam_core CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json tbeam_options)
target_compile_definitions(tbeam PRIVATE
  TBEAM_VERSION="${PROJECT_VERSION}")

# The paper's case built into the binary (`tbeam figures` without CASE).
file(READ ${PROJECT_SOURCE_DIR}/cases/uic60_paper.toml TBEAM_PAPER_CASE_TEXT)
configure_file(builtin_case.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/builtin_case.hpp @ONLY)
target_include_directories(tbeam PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/cases/uic60_paper.toml)
