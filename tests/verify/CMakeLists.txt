tbeam_add_test(test_verify unit SOURCES test_study.cpp test_case_keys.cpp test_process.cpp
               test_sweep_files.cpp test_enums.cpp test_closed_form.cpp test_summary.cpp
               test_figures.cpp test_study_runner.cpp test_export_calculix.cpp test_ci_set.cpp LIBS tbeam_verify)
# the module's private readers (verify/src/sweep_files.hpp)
target_include_directories(test_verify PRIVATE ${PROJECT_SOURCE_DIR}/verify/src)
