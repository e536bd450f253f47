tbeam_add_test(test_verify unit SOURCES test_study.cpp test_case_keys.cpp test_process.cpp
               test_sweep_files.cpp LIBS tbeam_verify)
# the module's private readers (verify/src/sweep_files.hpp)
target_include_directories(test_verify PRIVATE ${PROJECT_SOURCE_DIR}/verify/src)
