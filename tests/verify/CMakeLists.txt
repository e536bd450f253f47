tbeam_add_test(test_verify unit SOURCES test_study.cpp test_case_keys.cpp test_process.cpp LIBS tbeam_verify)
